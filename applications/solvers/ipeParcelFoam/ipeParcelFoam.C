/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Application
    ipeParcelFoam

Group
    grpLagrangianSolvers

Description
    Tracks a cloud of inhomogeneous prolate ellipsoids (basicEllipsoidCloud)
    on a frozen incompressible flow field with its own time step, as
    uncoupledKinematicParcelFoam does for kinematic parcels.

    The run ends early, written, once every injection model has finished
    and no parcel is in flight.

    Reads U from the start time, nu and rhoInf from
    constant/transportProperties, gravity from constant/g and the cloud from
    constant/<cloud>Properties.

Usage
    \b ipeParcelFoam [OPTION]

      - \par -cloud \<name\>
        Cloud name (default ipeCloud)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "basicEllipsoidCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Track a cloud of inhomogeneous prolate ellipsoids on a frozen"
        " incompressible flow field"
    );
    argList::addOption("cloud", "name", "Cloud name (default: ipeCloud)");

    #include "setRootCase.H"
    #include "createTime.H"

    // An endTime before the start would run no step and end as if complete
    if (runTime.endTime().value() < runTime.startTime().value())
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "endTime " << runTime.endTime().value()
            << " is before the start time " << runTime.startTime().value()
            << " (startFrom "
            << runTime.controlDict().getOrDefault<word>("startFrom", "startTime")
            << "): nothing would be computed" << exit(FatalIOError);
    }

    #include "createMesh.H"
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    // Wall-clock time of the time loop, finer than ClockTime (whole seconds),
    // for benchmarks (bench/cloud)
    const clockTime loopClock;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        Info<< "Evolving " << cloud.name() << endl;
        cloud.evolve();

        if
        (
            cloud.injectionFinished(runTime.value())
         && cloud.nInFlight() == 0
         && !runTime.end()
        )
        {
            // Nothing injected at all (no positions, no parcels): a run that
            // would stop here, exit 0 and look complete, with zero deposits
            label nAdded = 0;
            for (const auto& inj : cloud.injectors())
            {
                nAdded += inj.parcelsAddedTotal();
            }
            if (nAdded == 0)
            {
                FatalErrorInFunction
                    << "Cloud " << cloud.name() << ": injection is over at t = "
                    << runTime.timeName() << " and no parcel was injected:"
                    << " check the injection models (positionsFile, SOI,"
                    << " duration, parcel counts) in "
                    << cloud.particleProperties().objectPath()
                    << exit(FatalError);
            }
            Info<< "All parcels deposited, escaped or removed: stopping" << nl
                << endl;
            runTime.writeAndEnd();
            // KinematicCloud writes its output properties (injection state,
            // ipe's counts) only at write times it saw in postEvolve
            cloud.writeCounts();
            cloud.outputProperties().writeObject
            (
                IOstream::ASCII,
                IOstream::currentVersion,
                runTime.writeCompression(),
                true
            );
        }
        else
        {
            runTime.write();
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "ipe: time loop wall clock " << loopClock.elapsedTime() << " s" << nl
        << endl;
    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
