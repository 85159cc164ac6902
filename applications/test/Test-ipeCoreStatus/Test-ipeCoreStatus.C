/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Application
    Test-ipeCoreStatus

Description
    Smoke test of src/foam/coreStatus: prints the name and message of C-core
    status codes and passes success and a warning code through ipeCheck.
    With -fatal it passes IPE_EINVAL through ipeCheck (must end in a
    FOAM FATAL ERROR); with -fatalIO it passes IPE_EDOMAIN through ipeCheckIO
    on a small dictionary (must end in a FOAM FATAL IO ERROR naming the key).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "dictionary.H"
#include "IStringStream.H"
#include "ipeCoreStatus.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noCheckProcessorDirectories();
    argList::addBoolOption("fatal", "end with a fatal ipeCheck (IPE_EINVAL)");
    argList::addBoolOption("fatalIO", "end with a fatal ipeCheckIO (IPE_EDOMAIN)");

    #include "setRootCase.H"

    for (const int s : {IPE_SUCCESS, IPE_WPROTRUDES, IPE_EINVAL, IPE_EDOMAIN})
    {
        Info<< "status " << s << " " << ipeStatusName(s) << ": "
            << ipeStatusMessage(s).c_str() << nl;
    }

    ipeCheck(IPE_SUCCESS, "Test-ipeCoreStatus success");
    Info<< "ipeCheck(IPE_SUCCESS) returned" << nl;

    ipeCheck(IPE_WPROTRUDES, "Test-ipeCoreStatus warning");
    Info<< "ipeCheck(IPE_WPROTRUDES) returned" << nl;

    dictionary dict(IStringStream("aspectRatio 0.5; mass 1e-9;")());
    dict.name() = "testDict";
    ipeCheckIO(IPE_SUCCESS, "", dict, "mass");
    Info<< "ipeCheckIO(IPE_SUCCESS) returned" << nl;

    if (args.found("fatal"))
    {
        ipeCheck(IPE_EINVAL, "Test-ipeCoreStatus -fatal");
    }
    if (args.found("fatalIO"))
    {
        ipeCheckIO
        (
            IPE_EDOMAIN,
            "aspect ratio 0.5 < 1: a prolate ellipsoid needs a >= 1",
            dict,
            "aspectRatio"
        );
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
