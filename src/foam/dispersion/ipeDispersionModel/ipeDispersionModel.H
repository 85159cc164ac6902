/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::ipeDispersionModel

Description
    Turbulent dispersion of ipe parcels by eddy interaction (Gosman &
    Ioannides 1983, as OpenFOAM's stochasticDispersionRAS and
    gradientDispersionRAS), the base of ipe's dispersion models, selected at
    run time by subModels.dispersionModel of the cloud's properties (none:
    no model). The fluid velocity the core sees over a sub-step is the mean
    velocity plus a fluctuation u' that stays fixed for the life of an eddy,

        tau_e = min(k/epsilon, C_mu^(3/4) k^(3/2)/(epsilon |U_p - U - u'|)),

    the eddy lifetime or the time to cross it; the sub-step ends no later
    than the eddy, so the core's error control sees a smooth fluid. The
    velocity gradient stays the mean one. The form of u' is the derived
    model's: ipeStochasticDispersion, ipeGradientDispersion (the continuous
    random walk ipeLangevinDispersion, langevinDispersionRAS, overrides
    perturb and uses this class's fields and wall data). The physics
    (lifetime, crossing time, draws, fluctuation, damping) is the C core's
    ipe_eddy (src/core/ipe_eddy.h); this class gathers the fields a parcel's
    sub-step needs there (k, epsilon, the wall damping of its cell).

    xi, three standard normal numbers, is drawn once per eddy and kept on
    the parcel (KinematicParcel's UTurb, dimensionless here); u' is formed
    from xi with k (and -grad k) of the parcel's cell at every sub-step, so
    it follows k along the eddy. The end of the eddy is kept as the parcel's
    age at which it ends (KinematicParcel's tTurb). The random numbers are a
    function of the parcel's identity (release position and type name, the
    cloud's seed) and of the previous xi, or the time step index at the
    first draw (ipe_random.h): the same in serial, in parallel and after a
    restart.

    wallNormalDamping (in <model>Coeffs, default off): near a wall the
    fluctuation's component along the wall normal n is scaled by

        f = 1 - exp(-0.02 y+),   y+ = y u_tau/nu,

    the damping of the wall-normal fluctuation of Matida et al. (2004) after
    Wang & James (1999) (doc/numerics.md §3.2): the isotropic u' throws
    particles across the viscous sublayer, where the real wall-normal
    fluctuation vanishes. y and n are those of the cell centre to the nearest
    wall point, u_tau = sqrt((nu + nut)|snGrad U|) that of the nearest wall
    face (nut from the registry or the start time, 0 if there is none), all
    on the cloud's wall search (the walls of all processors). For a frozen
    field (ipeParcelFoam) they are computed once, at the first evolution;
    otherwise (the function object in a solver, whose U and nut change) at
    every evolution, from the flow of that time, so that a restart finds
    the damping of the continuous run (issue 23). A nut read from the start
    time is written with the run's times, as k and epsilon.

    k comes from the field k; epsilon from the field epsilon, or from omega
    as C_mu k omega (k-omega models, C_mu = beta* = 0.09); each is taken from
    the object registry (the solver's turbulence model) or, for a frozen
    field (ipeParcelFoam) only, read once from the start time's directory
    and then written with the run's times (so that a restart finds them).
    A live flow without them (a laminar solver) is a FatalIOError.

Usage
    \verbatim
    subModels
    {
        dispersionModel stochasticDispersionRAS; // gradientDispersionRAS, none
        stochasticDispersionRASCoeffs { wallNormalDamping yes; } // optional
    }
    \endverbatim

    KinematicCloud reads the same entry: for an ipe cloud its own dispersion
    model is none (the cloud enters the name in KinematicCloud's table as
    NoDispersion, EllipsoidCloud::preCheck), since ipe's acts in the
    parcels' sub-steps.

SourceFiles
    ipeDispersionModel.C

\*---------------------------------------------------------------------------*/

#ifndef ipeDispersionModel_H
#define ipeDispersionModel_H

#include "volFields.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "ipe_eddy.h"
#include "ipeParticleType.H"

namespace Foam
{

class ipeWallSearch;

/*---------------------------------------------------------------------------*\
                     Class ipeDispersionModel Declaration
\*---------------------------------------------------------------------------*/

class ipeDispersionModel
{
    // Private data

        //- The file that selects the model (for messages)
        fileName file_;

        //- Key of the parcels' random numbers (ipe_eddy_seed of the cloud's
        //  ipe.seed)
        uint64_t seed_;

        //- The fields of an evolution: from the registry, or owned
        const volScalarField* k_;
        const volScalarField* epsilon_;

        //- Fields read from the start time (a frozen flow): registered,
        //  written with the run's times, kept
        autoPtr<volScalarField> kOwn_;
        autoPtr<volScalarField> epsilonOwn_;
        autoPtr<volScalarField> omegaOwn_;
        autoPtr<volScalarField> nutOwn_;

        //- epsilon = beta* k omega, for one evolution
        autoPtr<volScalarField> epsilonDerived_;

        //- Damp the wall-normal fluctuation
        bool wallNormalDamping_;

        //- Per cell: the damping factor f (wallNormalDamping only), the
        //  unit vector to the nearest wall point, the distance to it and
        //  u_tau of its wall face (computed at the first evolution of a
        //  frozen field, at every evolution of a live one)
        scalarField fWall_;
        vectorField nWall_;
        scalarField yWall_;
        scalarField uTauWall_;


    // Private Member Functions

        //- A field from the registry, or (frozenFlow only) read from the
        //  start time, or null
        const volScalarField* lookupOrRead
        (
            const word& name,
            autoPtr<volScalarField>& own,
            const bool frozenFlow
        ) const;

        //- The wall data (nWall_, yWall_, uTauWall_, fWall_) from the
        //  walls and the flow; frozenFlow: for the log (computed once, or
        //  at every evolution)
        void setWallData
        (
            const bool frozenFlow,
            const ipeWallSearch& walls,
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& mu
        );

        //- No copy construct, no copy assignment
        ipeDispersionModel(const ipeDispersionModel&) = delete;
        void operator=(const ipeDispersionModel&) = delete;


protected:

    // Protected data

        const fvMesh& mesh_;


    // Protected Member Functions

        //- The fields k and epsilon of this evolution
        const volScalarField& k() const
        {
            return *k_;
        }
        const volScalarField& epsilon() const
        {
            return *epsilon_;
        }

        //- Per cell: the unit vector from its centre to the nearest wall
        //  point, the distance to it, u_tau of that wall (needsWalls())
        const vectorField& nWall() const
        {
            return nWall_;
        }
        const scalarField& yWall() const
        {
            return yWall_;
        }
        const scalarField& uTauWall() const
        {
            return uTauWall_;
        }

        //- The file that selects the model (for messages)
        const fileName& file() const
        {
            return file_;
        }

        //- The key of the parcels' random numbers
        uint64_t seed() const
        {
            return seed_;
        }

        //- The form of the fluctuation (ipe_eddy_form)
        virtual ipe_eddy_form form() const = 0;

        //- The form's own data at cell celli (the gradient form's grad k)
        virtual void formSite(const label celli, ipe_eddy_site& site) const
        {}


public:

    //- Runtime type information
    TypeName("ipeDispersionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            ipeDispersionModel,
            dictionary,
            (
                const dictionary& subModels,
                const fvMesh& mesh,
                const label seed
            ),
            (subModels, mesh, seed)
        );


    // Constructors

        //- Construct for a cloud's mesh; subModels: the cloud's subModels
        //  (the model's Coeffs, the file for messages), seed: its ipe.seed;
        //  damping: the Coeffs may switch wallNormalDamping (else they may
        //  hold no entry)
        ipeDispersionModel
        (
            const word& modelName,
            const dictionary& subModels,
            const fvMesh& mesh,
            const label seed,
            const bool damping = true
        );


    // Selectors

        //- The model of subModels.dispersionModel (not none)
        static autoPtr<ipeDispersionModel> New
        (
            const dictionary& subModels,
            const fvMesh& mesh,
            const label seed
        );

        //- Is a model of this name in the table?
        static bool found(const word& modelName);

        //- The names of the table, sorted
        static wordList models();


    //- Destructor
    virtual ~ipeDispersionModel() = default;


    // Member Functions

        //- Does the model need the cloud's wall search (wallNormalDamping)?
        virtual bool needsWalls() const
        {
            return wallNormalDamping_;
        }

        //- Look up (or read) k and epsilon for an evolution (store), or
        //  release the registry's (not store); U, rho, mu: the cloud's
        //  carrier fields, walls: its wall search (for the wall damping;
        //  may be null if needsWalls() is false), frozenFlow: the flow
        //  does not change (the damping is then computed once)
        virtual void cacheFields
        (
            const bool store,
            const bool frozenFlow,
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& mu,
            const ipeWallSearch* walls
        );

        //- The sub-step's perturbation. On the fluid velocity Uc at the
        //  parcel (position x, cell celli, released at x0, of type ptype)
        //  add the fluctuation of the current eddy, drawing a new one if
        //  the last has ended (its end tEnd <= the parcel's age); xi and
        //  tEnd are the parcel's UTurb and tTurb. Returns the time left in
        //  the eddy [s], the longest the sub-step may be (GREAT where there
        //  is no turbulence).
        virtual scalar perturb
        (
            const label celli,
            const point& x,
            const point& x0,
            const ipeParticleType& ptype,
            const label timeIndex,
            const scalar age,
            const vector& Up,
            vector& Uc,
            vector& xi,
            scalar& tEnd
        ) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
