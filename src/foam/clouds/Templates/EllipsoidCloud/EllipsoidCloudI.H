/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

template<class CloudType>
inline const Foam::PtrList<Foam::ipeParticleType>&
Foam::EllipsoidCloud<CloudType>::types() const
{
    return types_;
}


template<class CloudType>
inline const Foam::volTensorField&
Foam::EllipsoidCloud<CloudType>::gradU() const
{
    return *gradU_;
}


template<class CloudType>
inline const Foam::ipeWallSearch&
Foam::EllipsoidCloud<CloudType>::wallSearch() const
{
    return *wallSearch_;
}


template<class CloudType>
inline const Foam::ipeNearWall*
Foam::EllipsoidCloud<CloudType>::nearWall() const
{
    return nearWall_.valid() ? &nearWall_() : nullptr;
}


template<class CloudType>
inline const Foam::ipeDispersion*
Foam::EllipsoidCloud<CloudType>::ipeDispersionModel() const
{
    return dispersion_;
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::interception() const
{
    return interception_;
}


template<class CloudType>
inline Foam::scalar Foam::EllipsoidCloud<CloudType>::maxAge() const
{
    return maxAge_;
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::velocityFromFluid() const
{
    return velocityFromFluid_;
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::omegaFromFluid() const
{
    return omegaFromFluid_;
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::skipInjectionMove
(
    const parcelType& p
)
{
    if (&p != injecting_)
    {
        return false;
    }
    injecting_ = nullptr;
    return true;
}


template<class CloudType>
inline ipe_counters& Foam::EllipsoidCloud<CloudType>::work()
{
    return work_;
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countEscaped
(
    const label ptype,
    const label patchi
)
{
    ++escaped_[ptype];
    ++escapedOnPatch_[patchi];
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countRemoved(const label ptype)
{
    ++removed_[ptype];
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countSubStep(const label celli)
{
    if (subSteps_.valid())
    {
        subSteps_()[celli] += 1;
    }
}


// ************************************************************************* //
