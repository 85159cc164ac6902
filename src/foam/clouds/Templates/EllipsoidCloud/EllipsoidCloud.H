/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::EllipsoidCloud

Description
    Cloud layer for inhomogeneous prolate ellipsoids on top of KinematicCloud
    (as MPPICCloud is): KinematicCloud keeps providing the injection models,
    patch interaction, cloud function objects, parcel I/O, parallel transfer
    and statistics users know; this layer adds

    - the particle types, each validated once by the C core (ipeParticleType);
    - grad(U), computed once per flow field, for the parcels' interpolation;
    - initial orientation and velocities of injected parcels, and an option
      to release every injected parcel once per type with identical initial
      state;
    - the wall search for interception (ipeWallSearch);
    - the accounting: injected = in flight + deposited + escaped + removed,
      per type, checked every step (FatalError if a parcel goes missing).

    All physics is in the C core (src/core).

Usage
    In constant/<cloudName>Properties, beside KinematicCloud's
    solution / constantProperties / subModels / cloudFunctions:
    \verbatim
    ipe
    {
        types
        {
            homogeneous { lambda 20; dEq 5e-6; rho 2400; }
            heavyEnd
            {
                lambda 20; dEq 5e-6; rho 2400;
                inclusion
                {
                    mode fixedMass; massRatio 0.05;
                    dsByDeq 0.15; offsetBySemiAxes (0.8 0 0);
                }
            }
        }
        integration
        {
            method      etd2;       // etd2 | etd3 | dopri5 | rk4 | heun2
            model       coupled;    // coupled | barycentre | decoupled
                                    // | inertiaFree | auto
            rtol        1e-3;
        }
        releaseEveryType        yes;
        initialOrientation      random;     // random | fixed
        // eulerAngles          (0 0 0);    // z-x-z [deg], with fixed
        initialVelocity         zero;       // zero | fluid
        initialAngularVelocity  zero;       // zero | fluid
        seed                    1;
        maxAge                  0.5;        // [s]; 0 = never removed
        interception            yes;
        reportInterval          1;          // flow steps between reports
        writeSubSteps           no;         // <cloud>:subSteps per cell
    }
    \endverbatim

    \table
        Property        | Description                         | Required | Default
        types           | particle types (ipeParticleType)    | yes      |
        integration     | integrator settings                 | no       | etd2, coupled
        releaseEveryType| one parcel per type per injection   | no       | yes
        initialOrientation | random or fixed                  | no       | random
        eulerAngles     | z-x-z Euler angles [deg] (fixed)    | fixed    |
        initialVelocity | zero or fluid                       | no       | zero
        initialAngularVelocity | zero or fluid (half vorticity) | no     | zero
        seed            | key of the random orientations      | no       | 1
        maxAge          | parcels older are removed [s]       | no       | 0 (never)
        interception    | deposit when the surface touches    | no       | yes
        autoModelTolerance | error bound of model auto        | no       | 0.01
        reportInterval  | flow steps between accounting reports | no     | 1
        writeSubSteps   | write the sub-steps per cell        | no       | no
    \endtable

    integration: method, model, rtol, atolPositionBySemiAxis (1e-3),
    atolAngle [rad] (1e-3), maxSubStep [s], fixedSubStep [s].

    Deposition is counted by ipe's accounting lines in the log (and in the
    cloud's output properties): impaction and interception. OpenFOAM's own
    patch-interaction statistics ("stick") see only impaction, the centre
    reaching a wall face, since interception happens away from any face, and
    its "parcels added" counts releases (one parcel per type each); the log
    says so next to them every step. Every report also rewrites
    postProcessing/<cloud>/status, one line (time, counts, identity), which
    bin/ipeCheckRun checks against the case's latest time. With
    reportInterval N > 1 the report (OpenFOAM's cloud info, ipe's accounting
    with its identity check and status, and the per-step lines of the cloud
    and of ipeParcelFoam) is made every N-th flow step, at write times and
    at the end time only: with a small cloud the report costs more than the
    particles (the step's formatting and reductions do not divide over
    processors, and in parallel every line the master flushes wakes mpirun,
    which forwards it on one of the ranks' cores).

    writeSubSteps yes: the volScalarField <cloudName>:subSteps holds the
    integrator sub-steps taken in each cell since the start of the run
    (counted in the cell where a sub-step starts; read back on restart) and
    is written with the cloud: the particle work of a pilot run, by which
    ipeWorkDecomposition balances the processors of a parallel run.

    Steady mode (transient no; maxTrackTime; calcFrequency): OpenFOAM's
    injection models then also need a massFlowRate entry (any value: with
    parcelBasisType fixed and nParticle 1 it does not change what is
    injected); every evolution tracks a fresh cloud to completion and is
    then undone (KinematicCloud), so its accounting starts from zero and no
    lagrangian fields are written: the deposits are in patchPostProcessing
    and in the counts.

    Restart: the lagrangian fields are written with 17 significant digits
    whatever writePrecision is, and read back with the orientation
    renormalised (files of other precision are accepted to 10^(1 - p)), so
    a restart continues the run; the particle types are matched by name
    (the list may be reordered; a type of the saved parcels that is no
    longer defined is an error), and a time whose counts record parcels
    that its lagrangian fields do not hold is refused.

    A turbulent flow (constant/turbulenceProperties not laminar) is seen
    through its mean velocity U, plus the eddies' fluctuations with
    dispersionModel stochasticDispersionRAS or gradientDispersionRAS
    (ipeDispersionModel: over a sub-step, grad(U) the mean one), as the log says
    once.

    Every injection model must use parcelBasisType fixed with nParticle 1;
    particleForces must be empty (the core computes all forces); wall patches must stick (patchInteractionModel localInteraction or
    standardWallInteraction with type stick).

SourceFiles
    EllipsoidCloudI.H
    EllipsoidCloud.C

\*---------------------------------------------------------------------------*/

#ifndef EllipsoidCloud_H
#define EllipsoidCloud_H

#include "volFields.H"
#include "PtrList.H"
#include "ipeCloudSettings.H"
#include "ipeCloudAccounting.H"
#include "ipeWallSearch.H"
#include "ipeNearWall.H"
#include "ipeDispersionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class EllipsoidCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class EllipsoidCloud
:
    public CloudType
{
public:

    typedef CloudType cloudType;
    typedef typename CloudType::parcelType parcelType;
    typedef EllipsoidCloud<CloudType> ellipsoidCloudType;


private:

    // Private data

        //- The settings: the ipe block of the cloud properties
        ipeCloudSettings settings_;

        //- The flow field does not change (frozen-field solver)
        bool frozenFlow_;

        //- The counts, their restart and their report
        ipeCloudAccounting accounting_;

        //- Velocity gradient
        autoPtr<volTensorField> gradU_;

        //- The one wall search of the cloud: for interception, the
        //  near-wall fluid and the dispersion's wall damping, else null
        autoPtr<ipeWallSearch> wallSearch_;

        //- The near-wall band (U interpolated cellPointWall), else null:
        //  registered, interpolationCellPointWall applies it
        autoPtr<ipeNearWall> nearWall_;

        //- The ipe dispersion model, else null (dispersionModel none)
        autoPtr<ipeDispersionModel> dispersion_;

        //- Tracking data (interpolators) kept for a frozen flow field
        autoPtr<typename parcelType::trackingData> frozenTd_;

        //- The parcel being injected (its injection-time move is skipped)
        const parcelType* injecting_;

        //- Sub-steps per cell since the start (writeSubSteps), else null
        autoPtr<volScalarField> subSteps_;


    // Private Member Functions

        //- Run before KinematicCloud is constructed (it is the argument of
        //  its constructor, so nothing of the cloud can precede it): check
        //  the cloud's properties file (ipeCloudChecks), enter ipe's
        //  dispersion model in KinematicCloud's table as NoDispersion, and
        //  build the synchronised point interpolation (ipePointInterpolation)
        //  before the cloud's near-wall band or interpolators can build it.
        //  Returns cloudName.
        static const word& preCheck(const word& cloudName, const fvMesh& mesh);

        //- The sub-step field, the start-up lines of the log
        void readSettings();

        //- The wall search, the near-wall fluid and the dispersion model
        void setWallModels();

        //- Update grad(U) (once for a frozen field)
        void updateGradU();

        //- Look up the dispersion model's fields for an evolution, or
        //  release them (around KinematicCloud's pre/postEvolve)
        void cacheDispersion(const bool store);

        //- Make a call with Info silenced unless this is a report step
        template<class Call>
        void onReportStepsOnly(const Call& call);

        //- No copy assignment
        void operator=(const EllipsoidCloud&) = delete;


public:

    // Constructors

        //- Construct given carrier fields
        EllipsoidCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            const bool frozenFlow = false,
            const bool readFields = true
        );

        //- Copy constructor with new name
        EllipsoidCloud(EllipsoidCloud<CloudType>& c, const word& name);

        //- Copy constructor with new name - creates bare cloud
        EllipsoidCloud
        (
            const fvMesh& mesh,
            const word& name,
            const EllipsoidCloud<CloudType>& c
        );

        virtual autoPtr<Cloud<parcelType>> clone(const word& name)
        {
            return autoPtr<Cloud<parcelType>>
            (
                new EllipsoidCloud(*this, name)
            );
        }

        virtual autoPtr<Cloud<parcelType>> cloneBare(const word& name) const
        {
            return autoPtr<Cloud<parcelType>>
            (
                new EllipsoidCloud(this->mesh(), name, *this)
            );
        }


    //- Destructor
    virtual ~EllipsoidCloud() = default;


    // Member Functions

        // Access

            inline const ipeCloudSettings& settings() const;
            inline const PtrList<ipeParticleType>& types() const;
            inline const volTensorField& gradU() const;
            inline const ipeWallSearch& wallSearch() const;

            //- The ipe dispersion model, or nullptr (none)
            inline const ipeDispersionModel* dispersionModel() const;
            inline bool interception() const;
            inline scalar maxAge() const;
            inline bool velocityFromFluid() const;
            inline bool omegaFromFluid() const;
            inline ipe_counters& work();


        // Bookkeeping (called by the parcels)

            inline void countEscaped(const label ptype, const label patchi);
            inline void countRemoved(const label ptype);

            //- A sub-step of type ptype had particle Reynolds number re
            inline void countReynolds(const label ptype, const scalar re);

            //- One sub-step starts in cell celli (writeSubSteps)
            inline void countSubStep(const label celli);

            //- True, once, for the parcel being injected: its injection-time
            //  move is skipped, Cloud::move moves it over the whole step
            inline bool skipInjectionMove(const parcelType& p);


        // Cloud evolution

            //- Set the properties of a newly injected parcel, and release
            //  its copies for the other types
            void checkParcelProperties
            (
                parcelType& parcel,
                const scalar lagrangianDt,
                const bool fullyDescribed
            );

            //- Evolve the cloud
            void evolve();

            //- Move the parcels (KinematicCloud's motion)
            template<class TrackCloudType>
            void motion
            (
                TrackCloudType& cloud,
                typename parcelType::trackingData& td
            );

            //- Is this flow step one of the reports (every reportInterval-th
            //  step, write times, the end time)?
            bool reportStep() const;

            //- KinematicCloud's, with its per-step lines on report steps only
            void preEvolve();
            void postEvolve();

            //- Print the cloud information and check the accounting; at
            //  write times also store the counts (writeCounts)
            void info();

            //- Store the counts in the output properties, which
            //  KinematicCloud writes at write times (a solver writing them at
            //  another time calls this first)
            void writeCounts();

            //- Is any parcel in flight (on any processor)? Stops at the
            //  first: the deposited parcels stay in the cloud
            bool anyInFlight() const;

            //- Write the lagrangian fields with all the digits of a double,
            //  whatever writePrecision is: a restart continues the run
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;

            //- Has every injection model finished injecting by time t?
            bool injectionFinished(const scalar t) const;

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "EllipsoidCloudI.H"

#ifdef NoRepository
    #include "EllipsoidCloud.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
