/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

#include "basicEllipsoidParcel.H"
#include "Cloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(basicEllipsoidParcel, 0);
    defineTemplateTypeNameAndDebug(Cloud<basicEllipsoidParcel>, 0);
}

// ************************************************************************* //
