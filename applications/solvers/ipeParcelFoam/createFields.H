const word cloudName(args.getOrDefault<word>("cloud", "ipeCloud"));

Info<< "Reading transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const dimensionedScalar nu("nu", dimViscosity, transportProperties);
const dimensionedScalar rhoInf("rhoInf", dimDensity, transportProperties);
if (nu.value() <= 0 || rhoInf.value() <= 0)
{
    FatalIOErrorInFunction(transportProperties)
        << "nu = " << nu.value() << " and rhoInf = " << rhoInf.value()
        << " in " << transportProperties.name() << " must be > 0"
        << exit(FatalIOError);
}

// Written with the cloud, so that every written time is a complete restart
Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

volScalarField rho
(
    IOobject("rho", runTime.timeName(), mesh),
    mesh,
    rhoInf
);

volScalarField mu
(
    IOobject("mu", runTime.timeName(), mesh),
    mesh,
    rhoInf*nu
);

#include "readGravitationalAcceleration.H"

Info<< "Constructing cloud " << cloudName << endl;
basicEllipsoidCloud cloud(cloudName, rho, U, mu, g, true);
