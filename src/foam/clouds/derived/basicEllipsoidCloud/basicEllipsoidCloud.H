/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Typedef
    Foam::basicEllipsoidCloud

Description
    The ellipsoid cloud: EllipsoidCloud on KinematicCloud on Cloud of
    basicEllipsoidParcel.

\*---------------------------------------------------------------------------*/

#ifndef basicEllipsoidCloud_H
#define basicEllipsoidCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "EllipsoidCloud.H"
#include "basicEllipsoidParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef EllipsoidCloud<KinematicCloud<Cloud<basicEllipsoidParcel>>>
        basicEllipsoidCloud;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
