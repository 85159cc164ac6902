/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::ipeCloudChecks

Description
    The input policing of an ipe cloud at start-up: what KinematicCloud
    would accept but an ipe cloud cannot honour is refused with a
    FatalIOError naming the entry and the file, and what the cloud sees of
    the flow is stated once in the log.

SourceFiles
    ipeCloudChecks.C

\*---------------------------------------------------------------------------*/

#ifndef ipeCloudChecks_H
#define ipeCloudChecks_H

#include "fvMesh.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cloudSolution;

/*---------------------------------------------------------------------------*\
                       Class ipeCloudChecks Declaration
\*---------------------------------------------------------------------------*/

class ipeCloudChecks
{
    //- With interception on, refuse a wall patch whose interaction
    //  (localInteraction, standardWallInteraction) is not stick
    static void wallInteraction
    (
        const dictionary& particleProperties,
        const polyMesh& mesh,
        const bool interception
    );


public:

    //- Check constant/<cloudName>Properties before KinematicCloud builds
    //  its submodels from it: present, no duplicate entries (a dictionary
    //  merges them silently), a dispersionModel of ipe's table. Returns
    //  the file's subModels.dispersionModel (none if not given) and sets
    //  active to its solution.active.
    static word propertiesFile
    (
        const word& cloudName,
        const fvMesh& mesh,
        bool& active
    );

    //- Check the submodels KinematicCloud built: one-way coupling, maxCo
    //  > 0, no particle forces, injection of single particles
    //  (parcelBasisType fixed, nParticle 1) and, with interception on,
    //  every wall patch sticking
    static void subModels
    (
        const dictionary& particleProperties,
        const polyMesh& mesh,
        const bool coupled,
        const bool interception
    );

    //- Refuse a moving or changing mesh (a dynamicFvMesh other than
    //  staticFvMesh), naming its motion from constant/dynamicMeshDict: the
    //  wall search, the near-wall band and the parcels' wall-distance
    //  bounds are built on the mesh's first geometry
    static void meshMotion(const fvMesh& mesh, const word& cloudName);

    //- Say once what the cloud sees of the flow: steady mode, a 2-D mesh,
    //  wedge and symmetry patches (parcels reflected), active MRF zones
    //  (constant/MRFProperties), a turbulent flow
    //  (constant/turbulenceProperties): RAS, or LES, under which a
    //  dispersion model (subModels.dispersionModel) is refused; a moving
    //  mesh is refused (meshMotion)
    static void statements
    (
        const fvMesh& mesh,
        const word& cloudName,
        const cloudSolution& solution,
        const word& UName,
        const dictionary& subModels
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
