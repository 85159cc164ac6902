/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

#include "ipeCloudAccounting.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ipeCloudAccounting::checkRestart(CloudType& cloud) const
{
    const Time& time = cloud.db().time();
    for (auto& p : cloud)
    {
        if (p.ptype() < 0 || p.ptype() >= typeMap_.size())
        {
            FatalErrorInFunction
                << "Cloud " << cloud.name() << " read from time "
                << time.timeName() << ": a parcel of particle type "
                << p.ptype() << " but the time records " << typeMap_.size()
                << " type(s) and " << cloud.particleProperties().name()
                << " defines " << typeNames_.size() << exit(FatalError);
        }
        p.ptype() = typeMap_[p.ptype()];
    }

    // Steady mode: every evolution is undone, no parcels are kept
    if (cloud.solution().steadyState())
    {
        return;
    }
    label recorded = 0;
    forAll(typeNames_, i)
    {
        recorded += injected0_[i] - escaped0_[i] - removed0_[i];
    }
    const label held = returnReduce(cloud.size(), sumOp<label>());
    if (held != recorded)
    {
        FatalErrorInFunction
            << "Cloud " << cloud.name() << " at time "
            << time.timeName() << ": its counts ("
            << cloud.outputProperties().objectPath() << ") record " << recorded
            << " parcels in flight or deposited, but its lagrangian fields hold "
            << held << ". Were they not reconstructed (reconstructPar"
            << " -noLagrangian) or not copied with the time? Restore "
            << time.timeName() << "/lagrangian/" << cloud.name()
            << ", restart from another time, or delete the time's uniform/"
            << "lagrangian/" << cloud.name() << " to start the cloud afresh"
            << exit(FatalError);
    }
    if (held == 0 && time.value() > 0 && !cloud.outputProperties().found("ipe"))
    {
        Info<< "ipe: cloud " << cloud.name() << " starts afresh at t = "
            << time.timeName() << ": no parcels and no counts"
            << " recorded there" << nl << endl;
    }
}


template<class CloudType>
void Foam::ipeCloudAccounting::report(const CloudType& cloud)
{
    typedef typename CloudType::parcelType parcelType;

    const label nt = typeNames_.size();
    const label np = patchNames_.size();
    labelList inFlight(nt, 0), impaction(nt, 0), interception(nt, 0);
    labelList depositedOnPatch(np, 0);
    for (const parcelType& p : cloud)
    {
        switch (p.fate())
        {
            case parcelType::fImpaction:
                ++impaction[p.ptype()];
                ++depositedOnPatch[p.depositPatch()];
                break;
            case parcelType::fInterception:
                ++interception[p.ptype()];
                ++depositedOnPatch[p.depositPatch()];
                break;
            default:
                ++inFlight[p.ptype()];
        }
    }
    labelList injected(injected_), escaped(escaped_), removed(removed_);
    labelList escapedOnPatch(escapedOnPatch_);
    labelList work({label(work_.steps), label(work_.rhs), label(work_.rejects)});
    // each processor's sub-steps of this step
    labelList reHist(reHist_);
    labelList stepsOf(Pstream::nProcs(), 0);
    stepsOf[Pstream::myProcNo()] = label(work_.steps) - stepsReported_;
    stepsReported_ = label(work_.steps);

    sumOverProcessors
    ({
        &inFlight, &impaction, &interception, &depositedOnPatch, &injected,
        &escaped, &removed, &escapedOnPatch, &work, &reHist, &stepsOf
    });
    forAll(injected, i)
    {
        injected[i] += injected0_[i];
        escaped[i] += escaped0_[i];
        removed[i] += removed0_[i];
    }
    forAll(escapedOnPatch, i)
    {
        escapedOnPatch[i] += escapedOnPatch0_[i];
    }

    const Time& time = cloud.db().time();
    Info<< "    ipe: injected = in flight + deposited (impaction + interception)"
        << " + escaped + removed" << nl;
    forAll(typeNames_, i)
    {
        const label deposited = impaction[i] + interception[i];
        Info<< "        " << typeNames_[i] << ": " << injected[i] << " = "
            << inFlight[i] << " + " << deposited << " (" << impaction[i] << " + "
            << interception[i] << ") + " << escaped[i] << " + " << removed[i]
            << nl;
        if (injected[i] != inFlight[i] + deposited + escaped[i] + removed[i])
        {
            FatalErrorInFunction
                << "Particle accounting violated for type " << typeNames_[i]
                << " of cloud " << cloud.name() << " at t = "
                << time.timeName() << ": injected " << injected[i]
                << " != in flight " << inFlight[i] << " + deposited " << deposited
                << " + escaped " << escaped[i] << " + removed " << removed[i]
                << ": " << injected[i] - (inFlight[i] + deposited + escaped[i] + removed[i])
                << " parcel(s) lost" << exit(FatalError);
        }
    }
    // Every patch a parcel can end on, zeros included (not the constraint
    // patches: empty, symmetry, cyclic, wedge)
    forAll(depositedOnPatch, patchi)
    {
        const polyPatch& pp = cloud.mesh().boundaryMesh()[patchi];
        if
        (
            depositedOnPatch[patchi] || escapedOnPatch[patchi]
         || !polyPatch::constraintType(pp.type())
        )
        {
            Info<< "        patch " << pp.name() << ": deposited "
                << depositedOnPatch[patchi] << ", escaped "
                << escapedOnPatch[patchi] << nl;
        }
    }

    // What OpenFOAM's own lines above count, with ipe's numbers beside them
    label releases = 0;
    for (const auto& inj : cloud.injectors())
    {
        releases += inj.parcelsAddedTotal();
    }
    Info<< "        OpenFOAM's counts above: 'parcels added' " << releases
        << " counts releases";
    if (cloud.settings().releaseEveryType() && nt > 1)
    {
        Info<< " (each released as one parcel of each of the " << nt
            << " types)";
    }
    Info<< ", 'stick' impaction only (the " << sum(interception)
        << " deposit(s) by interception touch no face)" << nl;
    Info<< "        integrator: " << work[0] << " sub-steps, " << work[1]
        << " rhs evaluations, " << work[2] << " rejections" << nl;
    if (Pstream::parRun())
    {
        // The step's sub-steps on the busiest processor against all: the
        // time loop waits for the busiest one at every step
        const label busiest = max(stepsOf), step = sum(stepsOf);
        busiestSum_ += busiest;
        allSum_ += step;
        Info<< "        load balance: " << step << " sub-steps this step, "
            << busiest << " on the busiest of " << Pstream::nProcs()
            << " processors; since the start " << allSum_ << " in all, "
            << busiestSum_ << " on the busiest: speed-up at most "
            << (busiestSum_ > 0 ? allSum_/busiestSum_ : scalar(1))
            << " from the particle work" << nl;
    }

    reportReynolds(cloud.name(), reHist);

    writeStatus
    (
        time, cloud.name(), cloud.solution().steadyState(), injected,
        inFlight, impaction, interception, escaped, removed
    );
}


// ************************************************************************* //
