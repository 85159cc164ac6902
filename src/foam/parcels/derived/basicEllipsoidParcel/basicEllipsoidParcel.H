/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Typedef
    Foam::basicEllipsoidParcel

Description
    The ellipsoid parcel: EllipsoidParcel on KinematicParcel on particle.

\*---------------------------------------------------------------------------*/

#ifndef basicEllipsoidParcel_H
#define basicEllipsoidParcel_H

#include "particle.H"
#include "KinematicParcel.H"
#include "EllipsoidParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef EllipsoidParcel<KinematicParcel<particle>> basicEllipsoidParcel;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
