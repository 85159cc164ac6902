/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

template<class CloudType>
inline const Foam::ipeCloudSettings&
Foam::EllipsoidCloud<CloudType>::settings() const
{
    return settings_;
}


template<class CloudType>
inline const Foam::PtrList<Foam::ipeParticleType>&
Foam::EllipsoidCloud<CloudType>::types() const
{
    return settings_.types();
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
inline const Foam::ipeDispersionModel*
Foam::EllipsoidCloud<CloudType>::dispersionModel() const
{
    return dispersion_.get();
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::interception() const
{
    return settings_.interception();
}


template<class CloudType>
inline Foam::scalar Foam::EllipsoidCloud<CloudType>::maxAge() const
{
    return settings_.maxAge();
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::velocityFromFluid() const
{
    return settings_.velocityFromFluid();
}


template<class CloudType>
inline bool Foam::EllipsoidCloud<CloudType>::omegaFromFluid() const
{
    return settings_.omegaFromFluid();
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
    return accounting_.work();
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countEscaped
(
    const label ptype,
    const label patchi
)
{
    accounting_.countEscaped(ptype, patchi);
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countRemoved(const label ptype)
{
    accounting_.countRemoved(ptype);
}


template<class CloudType>
inline void Foam::EllipsoidCloud<CloudType>::countReynolds
(
    const label ptype,
    const scalar re
)
{
    accounting_.countReynolds(ptype, re);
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
