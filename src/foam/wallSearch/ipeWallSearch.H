/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::ipeWallSearch

Description
    Nearest wall point for the interception check: the ellipsoid touches a
    wall when the distance from its centre to the nearest wall point is at
    most its support function along that direction (ipe_body_support).

    Every processor holds the triangulated faces of *all* wall patches (they
    are gathered once), so the nearest wall point - and with it every
    interception - is the same however the mesh is decomposed. Cells that
    no particle in them can reach a wall from are flagged once, so the
    search runs only in the near-wall layer.

SourceFiles
    ipeWallSearch.C

\*---------------------------------------------------------------------------*/

#ifndef ipeWallSearch_H
#define ipeWallSearch_H

#include "polyMesh.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"
#include "PackedBoolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ipeWallSearch Declaration
\*---------------------------------------------------------------------------*/

class ipeWallSearch
{
    // Private data

        //- All wall faces, triangulated; region = patch index
        triSurface walls_;

        //- Octree search on walls_
        autoPtr<triSurfaceSearch> search_;

        //- Cells from which a particle of reach <= reach_ may touch a wall
        PackedBoolList nearWall_;

        //- The reach the cell flags were built for [m]
        scalar reach_;


public:

    // Constructors

        //- Construct for the mesh and the largest semi-axis of any particle
        //  type [m]
        ipeWallSearch(const polyMesh& mesh, const scalar reach);


    // Member Functions

        //- Can a particle in this cell touch a wall?
        bool nearWall(const label celli) const
        {
            return nearWall_.test(celli);
        }

        //- Number of wall triangles (over all processors)
        label size() const
        {
            return walls_.size();
        }

        //- Nearest wall point to x within distance reach [m]; false if none.
        //  On success pw is the point and patchi its patch.
        bool nearest
        (
            const point& x,
            const scalar reach,
            point& pw,
            label& patchi
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
