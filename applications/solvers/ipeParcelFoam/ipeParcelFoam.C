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
    and no parcel is in flight: one more (empty) step is taken as a write
    time, so that every cloud function object writes what it recorded.

    The flow step deltaT does not change the answer: parcels sub-step by
    maxCo and the integrator's tolerance within it. It sets how often the
    cloud is reported and can be written; the log gives the mean residence
    time and the cell-crossing time of the field as a guide.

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
#include "processorPolyPatch.H"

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

    // A guide to endTime and deltaT, from the field itself
    {
        const scalar V = gSum(mesh.V());
        scalar Q = 0;
        forAll(U.boundaryField(), patchi)
        {
            if (!isA<processorPolyPatch>(mesh.boundaryMesh()[patchi]))
            {
                Q += sum
                (
                    max
                    (
                        U.boundaryField()[patchi]
                      & mesh.Sf().boundaryField()[patchi],
                        scalar(0)
                    )
                );
            }
        }
        reduce(Q, sumOp<scalar>());
        Info<< "ipe: mean residence time of the flow V/Q = "
            << (Q > VSMALL ? V/Q : GREAT) << " s (V = " << V
            << " m3, outflow Q = " << Q << " m3/s): a guide to endTime (the run"
            << " stops by itself once nothing is in flight) and to deltaT, which"
            << " only sets how often the cloud is reported and can be written:"
            << " its sub-steps follow maxCo and the tolerance" << nl << endl;
    }

    Info<< "\nStarting time loop\n" << endl;

    // Wall-clock time of the time loop, finer than ClockTime (whole seconds),
    // for benchmarks (bench/cloud)
    const clockTime loopClock;

    bool stopping = false;
    while (runTime.loop())
    {
        // The step's lines on the cloud's report steps only (reportInterval):
        // in parallel each flushed line costs the ranks a wake-up of mpirun
        const bool report = cloud.reportStep();
        if (report)
        {
            Info<< "Time = " << runTime.timeName() << nl << endl;
            Info<< "Evolving " << cloud.name() << endl;
        }
        cloud.evolve();

        if
        (
            !stopping
         && cloud.injectionFinished(runTime.value())
         && !cloud.anyInFlight()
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
            // One more step, with nothing left to move, that is a write time
            // from its start: the cloud's function objects (patchPostProcessing)
            // and OpenFOAM's output properties then write what this step
            // recorded, as at any write time
            Info<< "All parcels deposited, escaped or removed: one more step,"
                << " written, and stop" << nl << endl;
            runTime.stopAt(Time::stopAtControls::saWriteNow);
            stopping = true;
        }

        runTime.write();

        if (report)
        {
            runTime.printExecutionTime(Info);
        }
    }

    Info<< "ipe: time loop wall clock " << loopClock.elapsedTime() << " s" << nl
        << endl;
    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
