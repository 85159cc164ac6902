/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::ipeCloudAccounting

Description
    The accounting of an ipe cloud: per particle type, injected = in flight +
    deposited (impaction + interception) + escaped + removed, checked at
    every report (FatalError if a parcel goes missing); per patch the
    deposits and escapes; the integrator's work and, in parallel, the load
    balance.

    Per type the particle Reynolds number of every sub-step since the run
    started (ipe_scales_reynolds, on d_eq: doc/model.md §3; kept in the output
    properties, entry ipe.reynolds, and continued on restart), counted in the
    core's fixed log-spaced histogram (16 bins a decade, ipe_scales.h),
    which adds exactly over the processors: its maximum and its 99th
    percentile (an upper bound within 15 %) are reported, serial and in
    parallel alike, and a type more than 1 % of whose sub-steps have
    Re_p >= 1, where Stokes drag no longer holds, is warned of once.

    The counts since the start of the run are kept in the cloud's output
    properties (uniform/lagrangian/<cloud>/<cloud>OutputProperties, entry
    ipe) and read back on restart, with the list of type names, by which
    the saved parcels' types are mapped (the list may be reordered), and the
    types' dictionaries: a type whose properties changed since the time a
    run restarts from is named in a warning. Every
    report rewrites postProcessing/<cloud>/status, one line (time, counts,
    identity), which bin/ipeCheckRun checks.

    Per-patch counts are over the non-processor patches only: they come
    first and are the same on every processor, while the number of
    processor patches differs between domains.

SourceFiles
    ipeCloudAccounting.C
    ipeCloudAccountingTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef ipeCloudAccounting_H
#define ipeCloudAccounting_H

#include "labelList.H"
#include "wordList.H"
#include "polyBoundaryMesh.H"
#include "IOdictionary.H"
#include "ipe_evolve.h"
#include "ipe_scales.h"
#include "scalarList.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class ipeCloudSettings;
class Time;

/*---------------------------------------------------------------------------*\
                     Class ipeCloudAccounting Declaration
\*---------------------------------------------------------------------------*/

class ipeCloudAccounting
{
    // Private data

        //- Names of the types and of the non-processor patches
        wordList typeNames_;
        wordList patchNames_;

        //- The types' dictionaries as given (ipe.types), recorded with the
        //  counts: a restart says which types changed since
        dictionary typeProperties_;

        //- Counts of the start time (global totals, the same on every
        //  processor) and this processor's increments since
        labelList injected0_, escaped0_, removed0_, escapedOnPatch0_;
        labelList injected_, escaped_, removed_, escapedOnPatch_;

        //- Saved type index -> current type index
        labelList typeMap_;

        //- Integrator work on this processor (rhs, sub-steps, rejections)
        ipe_counters work_;

        //- Re_p per type on this processor: histogram (IPE_RE_BINS a type)
        //  and maximum; whether the type was warned of
        labelList reHist_;
        scalarList reMax_;
        boolList reWarned_;

        //- Load balance in parallel: this processor's sub-steps at the last
        //  report, and since the start the sum over the steps of the busiest
        //  processor's sub-steps and of all processors' (their ratio bounds
        //  the speed-up the decomposition allows)
        label stepsReported_;
        scalar busiestSum_;
        scalar allSum_;


    // Private Member Functions

        //- Sum each list over the processors, all in one reduction (a
        //  collective per list synchronised the processors a dozen times a
        //  step)
        static void sumOverProcessors(std::initializer_list<labelList*> lists);

        //- A type's dictionary as one line, numbers to 17 digits (as
        //  recorded in the output properties, whatever writePrecision is)
        static string canonical(const dictionary& dict);

        //- Report Re_p per type from the histograms summed over the
        //  processors, warn of a type beyond Stokes drag
        void reportReynolds(const word& cloudName, const labelList& hist);

        //- The one-line status file postProcessing/<cloud>/status
        void writeStatus
        (
            const Time& time,
            const word& cloudName,
            const bool steady,
            const labelList& injected,
            const labelList& inFlight,
            const labelList& impaction,
            const labelList& interception,
            const labelList& escaped,
            const labelList& removed
        ) const;


public:

    // Constructors

        //- Construct with the counts of the start time from the cloud's
        //  output properties (zero if none are recorded)
        ipeCloudAccounting
        (
            const word& cloudName,
            const ipeCloudSettings& settings,
            const polyBoundaryMesh& patches,
            const IOdictionary& outputProperties,
            const word& timeName
        );


    // Member Functions

        // Counting (called by the cloud and its parcels)

            void countInjected(const label ptype)
            {
                ++injected_[ptype];
            }

            void countEscaped(const label ptype, const label patchi)
            {
                ++escaped_[ptype];
                ++escapedOnPatch_[patchi];
            }

            void countRemoved(const label ptype)
            {
                ++removed_[ptype];
            }

            ipe_counters& work()
            {
                return work_;
            }

            //- A sub-step of type ptype with particle Reynolds number re
            void countReynolds(const label ptype, const scalar re)
            {
                ++reHist_[ptype*IPE_RE_BINS + ipe_scales_reynolds_bin(re)];
                reMax_[ptype] = max(reMax_[ptype], re);
            }

            //- Start from zero (each steady-mode evolution tracks a fresh
            //  cloud and is then undone)
            void reset();


        // Restart

            //- Map the types of the parcels read back by name, and check that
            //  the lagrangian fields hold every parcel the counts record
            template<class CloudType>
            void checkRestart(CloudType& cloud) const;


        // Report

            //- Print the counts of every type and patch and the work, check
            //  the identity (FatalError if violated), rewrite the status file
            template<class CloudType>
            void report(const CloudType& cloud);

            //- Store the totals in the output properties (their ipe entry)
            void writeCounts(dictionary& outputProperties) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ipeCloudAccountingTemplates.C"
#endif

#endif

// ************************************************************************* //
