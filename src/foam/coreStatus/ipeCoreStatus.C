/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

#include "ipeCoreStatus.H"
#include "dictionary.H"
#include "error.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::word Foam::ipeStatusName(const int status)
{
    const char* name = ipe_status_name(status);
    return word(name ? name : "IPE_UNKNOWN");
}


Foam::string Foam::ipeStatusMessage(const int status)
{
    const char* msg = ipe_status_message(status);
    return string(msg ? msg : "unknown status");
}


void Foam::ipeCheck(const int status, const string& context)
{
    if (status < 0)
    {
        FatalErrorInFunction
            << "ipe core failed with " << ipeStatusName(status)
            << " (" << status << "): " << ipeStatusMessage(status).c_str()
            << nl << "    in " << context.c_str() << nl
            << exit(FatalError);
    }
    else if (status > 0)
    {
        WarningInFunction
            << "ipe core reports " << ipeStatusName(status)
            << " (" << status << "): " << ipeStatusMessage(status).c_str()
            << nl << "    in " << context.c_str() << endl;
    }
}


void Foam::ipeCheckIO
(
    const int status,
    const char* msg,
    const dictionary& dict,
    const word& key
)
{
    if (status == 0)
    {
        return;
    }

    const string text
    (
        (msg && msg[0]) ? string(msg) : ipeStatusMessage(status)
    );

    if (status < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Invalid entry '" << key << "' in " << dict.name() << ": "
            << text.c_str() << " [" << ipeStatusName(status) << "]" << nl
            << exit(FatalIOError);
    }
    else
    {
        IOWarningInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << ": "
            << text.c_str() << " [" << ipeStatusName(status) << "]" << endl;
    }
}


// ************************************************************************* //
