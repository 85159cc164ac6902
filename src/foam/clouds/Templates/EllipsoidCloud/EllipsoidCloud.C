/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

#include "EllipsoidCloud.H"
#include "fvcGrad.H"
#include "volPointInterpolation.H"
#include "IOdictionary.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "interpolationCellPointWall.H"
#include "ipeCoreStatus.H"
#include "ipe_quat.h"
#include "ipe_random.h"
#include "ipe_scales.h"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
const Foam::word& Foam::EllipsoidCloud<CloudType>::preCheck
(
    const word& cloudName,
    const fvMesh& mesh
)
{
    IOobject io
    (
        cloudName + "Properties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        FatalErrorInFunction
            << "Cloud " << cloudName << ": no file " << io.objectPath()
            << " (is the cloud name right?)" << exit(FatalError);
    }

    // A repeated keyword (e.g. two particle types of one name) would be
    // merged silently by the dictionary: read the file once more with
    // duplicates as errors (IOdictionary's own reading resets the mode)
    const fileName file(typeFilePath<IOdictionary>(io));
    dictionary props;
    {
        IFstream is(file);
        const entry::inputMode mode0 = entry::globalInputMode;
        entry::globalInputMode = entry::inputMode::ERROR;
        props.read(is);
        entry::globalInputMode = mode0;
    }

    // The dispersion models of ipe parcels (src/foam/dispersion) under
    // OpenFOAM's names; any other would be refused by the selector without
    // naming the file
    const dictionary& sub = props.subDict("subModels");
    const word dispersion(sub.getOrDefault<word>("dispersionModel", "none"));
    if
    (
        dispersion != "none"
     && dispersion != "stochasticDispersionRAS"
     && dispersion != "gradientDispersionRAS"
    )
    {
        FatalIOErrorInFunction(sub)
            << "subModels.dispersionModel in " << file << " is '"
            << dispersion << "': ipe parcels support none,"
            << " stochasticDispersionRAS and gradientDispersionRAS"
            << exit(FatalIOError);
    }
    return cloudName;
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::reportTurbulence() const
{
    IOobject io
    (
        "turbulenceProperties",
        this->db().time().constant(),
        this->mesh(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary turb(io);
    const word type(turb.getOrDefault<word>("simulationType", "laminar"));
    if (type == "laminar")
    {
        return;
    }
    word model;
    if (turb.found(type) && turb.subDict(type).found(type + "Model"))
    {
        model = turb.subDict(type).get<word>(type + "Model");
    }
    Info<< "ipe: the flow is turbulent (simulationType " << type.c_str();
    if (!model.empty())
    {
        Info<< ", " << type.c_str() << "Model " << model.c_str();
    }
    const word dispersion
    (
        this->subModelProperties().template get<word>("dispersionModel")
    );
    if (dispersion == "none")
    {
        Info<< "): cloud " << this->name() << " sees the mean velocity "
            << this->U().name() << " only (dispersionModel none)" << nl << endl;
    }
    else
    {
        Info<< "): cloud " << this->name() << " sees the mean velocity "
            << this->U().name() << " plus the fluctuations of dispersionModel "
            << dispersion.c_str() << "; grad(" << this->U().name()
            << ") stays the mean one" << nl << endl;
    }
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::checkRestart()
{
    // Types by name: typeMap_ (from readCounts) maps the saved index
    for (parcelType& p : *this)
    {
        if (p.ptype() < 0 || p.ptype() >= typeMap_.size())
        {
            FatalErrorInFunction
                << "Cloud " << this->name() << " read from time "
                << this->db().time().timeName() << ": a parcel of particle type "
                << p.ptype() << " but the time records " << typeMap_.size()
                << " type(s) and " << this->particleProperties().name()
                << " defines " << types_.size() << exit(FatalError);
        }
        p.ptype() = typeMap_[p.ptype()];
    }

    // Steady mode: every evolution is undone, no parcels are kept
    if (this->solution().steadyState())
    {
        return;
    }
    label recorded = 0;
    forAll(types_, i)
    {
        recorded += injected0_[i] - escaped0_[i] - removed0_[i];
    }
    const label held = returnReduce(this->size(), sumOp<label>());
    if (held != recorded)
    {
        FatalErrorInFunction
            << "Cloud " << this->name() << " at time "
            << this->db().time().timeName() << ": its counts ("
            << this->outputProperties().objectPath() << ") record " << recorded
            << " parcels in flight or deposited, but its lagrangian fields hold "
            << held << ". Were they not reconstructed (reconstructPar"
            << " -noLagrangian) or not copied with the time? Restore "
            << this->db().time().timeName() << "/lagrangian/" << this->name()
            << ", restart from another time, or delete the time's uniform/"
            << "lagrangian/" << this->name() << " to start the cloud afresh"
            << exit(FatalError);
    }
    if (held == 0 && this->db().time().value() > 0 && !this->outputProperties().found("ipe"))
    {
        Info<< "ipe: cloud " << this->name() << " starts afresh at t = "
            << this->db().time().timeName() << ": no parcels and no counts"
            << " recorded there" << nl << endl;
    }
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::writeStatus
(
    const labelList& injected,
    const labelList& inFlight,
    const labelList& impaction,
    const labelList& interception,
    const labelList& escaped,
    const labelList& removed
) const
{
    if (!Pstream::master())
    {
        return;
    }
    const label nInj = sum(injected), nFl = sum(inFlight), nImp = sum(impaction);
    const label nInt = sum(interception), nEsc = sum(escaped), nRem = sum(removed);
    const Time& time = this->db().time();
    const fileName dir(time.globalPath()/"postProcessing"/this->name());
    mkDir(dir);
    OFstream os(dir/"status");
    os  << "time " << time.timeName() << " timeIndex " << time.timeIndex()
        << " mode " << (this->solution().steadyState() ? "steady" : "transient")
        << " injected " << nInj << " inFlight " << nFl << " deposited "
        << nImp + nInt << " impaction " << nImp << " interception " << nInt
        << " escaped " << nEsc << " removed " << nRem << " identity "
        << (nInj == nFl + nImp + nInt + nEsc + nRem ? "ok" : "violated") << nl;
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::readSettings()
{
    ipeParticleType::checkKeys
    (
        ipeDict_,
        {
            "types", "integration", "releaseEveryType", "initialOrientation",
            "eulerAngles", "initialVelocity", "initialAngularVelocity", "seed",
            "maxAge", "interception", "autoModelTolerance", "reportInterval", "writeSubSteps"
        }
    );

    const dictionary& integ = ipeDict_.subOrEmptyDict("integration");
    ipeParticleType::checkKeys
    (
        integ,
        {
            "method", "model", "rtol", "atolPositionBySemiAxis", "atolAngle",
            "maxSubStep", "fixedSubStep"
        }
    );

    const dictionary& typesDict = ipeDict_.subDict("types");
    for (const entry& e : typesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(typesDict)
                << "Entry '" << e.keyword() << "' in " << typesDict.name()
                << " is not a particle-type dictionary" << exit(FatalIOError);
        }
        types_.append(new ipeParticleType(e.keyword(), e.dict(), integ));
    }
    if (types_.empty())
    {
        FatalIOErrorInFunction(typesDict)
            << "No particle types in " << typesDict.name() << exit(FatalIOError);
    }
    autoModel_ = integ.getOrDefault<word>("model", "") == "auto";

    autoTolerance_ = ipeDict_.getOrDefault<scalar>("autoModelTolerance", 0.01);
    releaseEveryType_ = ipeDict_.getOrDefault<bool>("releaseEveryType", true);
    if (!releaseEveryType_ && types_.size() > 1)
    {
        FatalIOErrorInFunction(ipeDict_)
            << "releaseEveryType is off but " << types_.size()
            << " particle types are defined in " << typesDict.name()
            << ": with several types every injected parcel is released once"
            << " per type" << exit(FatalIOError);
    }

    const word orient(ipeDict_.getOrDefault<word>("initialOrientation", "random"));
    if (orient == "random")
    {
        randomOrientation_ = true;
    }
    else if (orient == "fixed")
    {
        randomOrientation_ = false;
        eulerAngles_ = ipeDict_.get<vector>("eulerAngles")*constant::mathematical::pi/180;
    }
    else
    {
        FatalIOErrorInFunction(ipeDict_)
            << "Entry 'initialOrientation' in " << ipeDict_.name() << ": '"
            << orient << "' is neither random nor fixed" << exit(FatalIOError);
    }

    const auto zeroOrFluid = [this](const word& key)
    {
        const word v(ipeDict_.getOrDefault<word>(key, "zero"));
        if (v != "zero" && v != "fluid")
        {
            FatalIOErrorInFunction(ipeDict_)
                << "Entry '" << key << "' in " << ipeDict_.name() << ": '" << v
                << "' is neither zero nor fluid" << exit(FatalIOError);
        }
        return v == "fluid";
    };
    velocityFromFluid_ = zeroOrFluid("initialVelocity");
    omegaFromFluid_ = zeroOrFluid("initialAngularVelocity");

    seed_ = ipeDict_.getOrDefault<label>("seed", 1);
    maxAge_ = ipeDict_.getOrDefault<scalar>("maxAge", 0);
    if (maxAge_ < 0)
    {
        FatalIOErrorInFunction(ipeDict_)
            << "Entry 'maxAge' in " << ipeDict_.name() << " = " << maxAge_
            << " must be >= 0 (0: never removed)" << exit(FatalIOError);
    }
    interception_ = ipeDict_.getOrDefault<bool>("interception", true);
    reportInterval_ = ipeDict_.getOrDefault<label>("reportInterval", 1);
    if (reportInterval_ < 1)
    {
        FatalIOErrorInFunction(ipeDict_)
            << "Entry 'reportInterval' in " << ipeDict_.name() << " = "
            << reportInterval_ << " must be >= 1 (flow steps between reports)"
            << exit(FatalIOError);
    }

    if (ipeDict_.getOrDefault<bool>("writeSubSteps", false))
    {
        IOobject io
        (
            this->name() + ":subSteps",
            this->db().time().timeName(),
            this->mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        );
        // A restart continues the count of the time it starts from
        if (io.typeHeaderOk<volScalarField>(true))
        {
            subSteps_.reset(new volScalarField(io, this->mesh()));
        }
        else
        {
            io.readOpt() = IOobject::NO_READ;
            subSteps_.reset
            (
                new volScalarField(io, this->mesh(), dimensionedScalar(dimless, Zero))
            );
        }
    }

    Info<< "ipe cloud " << this->name() << ": " << types_.size()
        << " particle type(s)" << nl;
    for (const ipeParticleType& t : types_)
    {
        const ipe_body& b = t.body();
        Info<< "    " << t.name() << ": lambda " << b.lambda << ", dEq " << b.d_eq
            << " m, rho_p " << b.rho_p << " kg/m3, |rC| "
            << Foam::sqrt(sqr(b.rC_b[0]) + sqr(b.rC_b[1]) + sqr(b.rC_b[2]))
            << " m, model "
            << (autoModel_ ? "auto" : ipe_model_name(t.control().model))
            << ", method " << t.control().step->name
            << ", rtol " << t.control().rtol << nl;
        if (!autoModel_ && t.control().model == IPE_MODEL_TRANSLATION)
        {
            Info<< "        (its orientation does not enter its translation:"
                << " moved with translation only, 3 degrees of freedom; q and"
                << " omega stay as released)" << nl;
        }
    }
    Info<< "    releaseEveryType " << releaseEveryType_
        << ", initialOrientation " << orient
        << ", initialVelocity " << (velocityFromFluid_ ? "fluid" : "zero")
        << ", initialAngularVelocity " << (omegaFromFluid_ ? "fluid" : "zero")
        << ", seed " << seed_ << ", maxAge " << maxAge_
        << ", interception " << interception_
        << ", reportInterval " << reportInterval_
        << ", writeSubSteps " << subSteps_.valid() << nl
        << "    memory per parcel: " << sizeof(parcelType) << " bytes (the"
        << " kinematic parcel it extends: "
        << sizeof(typename parcelType::baseParcelType) << ")" << nl << endl;

    if (this->solution().steadyState())
    {
        Info<< "ipe: steady mode: every evolution tracks a fresh cloud for up to"
            << " maxTrackTime " << this->solution().maxTrackTime() << " s on the"
            << " current field and is then undone, so no lagrangian fields are"
            << " written: the answer is in the counts and the cloud functions'"
            << " records (patchPostProcessing)" << nl << endl;
    }
    if (this->mesh().nSolutionD() < 3)
    {
        Info<< "ipe: the mesh is " << this->mesh().nSolutionD() << "-D: the"
            << " parcels' translation is kept in its plane (as for"
            << " OpenFOAM's kinematic parcels), their orientation and rotation"
            << " stay 3-D" << nl << endl;
    }
    reportTurbulence();
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::checkSubModels() const
{
    // Two-way coupling would be silently one-way: ipe parcels put no momentum
    // back into the flow (UTrans stays zero)
    if (this->solution().coupled())
    {
        const dictionary& sol = this->particleProperties().subDict("solution");
        FatalIOErrorInFunction(sol)
            << "'coupled' in " << sol.name() << " is true: ipe clouds are one-way"
            << " coupled (the parcels put no momentum back into the flow);"
            << " set coupled false" << exit(FatalIOError);
    }

    // Forces of KinematicCloud would be silently unused: the C core computes
    // every force and torque (dispersion: preCheck)
    const dictionary& sub = this->subModelProperties();
    if (!sub.subDict("particleForces").empty())
    {
        FatalIOErrorInFunction(sub)
            << "subModels.particleForces in " << sub.name() << " must be empty:"
            << " ipe computes drag, gravity, buoyancy and torques in its core"
            << exit(FatalIOError);
    }

    const dictionary& inj = sub.subDict("injectionModels");
    for (const entry& e : inj)
    {
        if (!e.isDict())
        {
            continue;
        }
        const dictionary& d = e.dict();
        const word basis(d.get<word>("parcelBasisType"));
        if (basis != "fixed" || d.get<scalar>("nParticle") != 1)
        {
            FatalIOErrorInFunction(d)
                << "Injection model '" << e.keyword() << "' in " << d.name()
                << ": ipe tracks single particles; set parcelBasisType fixed"
                << " and nParticle 1" << exit(FatalIOError);
        }
    }
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::updateGradU()
{
    if (frozenFlow_ && gradU_.valid())
    {
        return;
    }
    gradU_.reset(new volTensorField("ipe:grad(U)", fvc::grad(this->U())));
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::selectModels()
{
    if (!autoModel_)
    {
        return;
    }
    // The fastest fluid time scale a particle meets: 1/max|grad U|
    const scalar gMaxGrad = gMax(mag(gradU_().primitiveField())());
    const scalar tFluid = 1/max(gMaxGrad, VSMALL);
    ipe_fluid f = {};
    f.mu = gAverage(this->mu().primitiveField());
    f.rho = gAverage(this->rho().primitiveField());
    forAll(types_, i)
    {
        ipe_model model;
        double err = 0;
        char msg[IPE_MSG_LEN] = "";
        ipeCheckIO
        (
            ipe_scales_select_model
            (
                &types_[i].body(), &f, tFluid, autoTolerance_, &model, &err
            ),
            msg,
            ipeDict_,
            "autoModelTolerance"
        );
        types_[i].setModel(model);
        Info<< "ipe: type " << types_[i].name() << ": tau_max/t_fluid = " << err
            << " (t_fluid = 1/max|grad U| = " << tFluid << " s, tolerance "
            << autoTolerance_ << "): model "
            << ipe_model_name(types_[i].control().model) << endl;
    }
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::syncPointInterpolation() const
{
    // OpenFOAM v1912's volPointInterpolation (used by cellPoint) marks a
    // point as a boundary point only on the processors that hold one of its
    // boundary faces, and synchronises the marks across processors only in
    // debug mode (calcBoundaryAddressing). A wall point on a processor
    // boundary whose wall faces all lie on the other processor then mixes
    // boundary and cell weights: U there differs from serial beyond
    // round-off, and so do the parcels passing it (bench/cloud/README.md).
    // Built here, once, with the debug switch on, the weights are serial's.
    if (!Pstream::parRun())
    {
        return;
    }
    const fvMesh& mesh = this->mesh();
    if
    (
        mesh.thisDb().foundObject<volPointInterpolation>
        (
            volPointInterpolation::typeName
        )
    )
    {
        Info<< "ipe: volPointInterpolation was built before the cloud:"
            << " cellPoint values at wall points on processor boundaries may"
            << " differ from serial (set DebugSwitches { volPointInterpolation"
            << " 1; } in system/controlDict to avoid it)" << nl << endl;
        return;
    }
    const int debug0 = volPointInterpolation::debug;
    volPointInterpolation::debug = 1;
    volPointInterpolation::New(mesh);
    volPointInterpolation::debug = debug0;
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::readCounts()
{
    const label nt = types_.size();
    // Per-patch counts over the non-processor patches only: they come first
    // and are the same on every processor, while the number of processor
    // patches differs between domains (lists of different sizes in a reduce)
    const label np = this->mesh().boundaryMesh().nNonProcessor();
    injected0_.setSize(nt, 0);
    escaped0_.setSize(nt, 0);
    removed0_.setSize(nt, 0);
    escapedOnPatch0_.setSize(np, 0);
    injected_.setSize(nt, 0);
    escaped_.setSize(nt, 0);
    removed_.setSize(nt, 0);
    escapedOnPatch_.setSize(np, 0);

    const dictionary& d = this->outputProperties().subOrEmptyDict("ipe");
    const auto readList = [&d](const word& key, const wordList& names, labelList& l)
    {
        const dictionary& s = d.subOrEmptyDict(key);
        forAll(names, i)
        {
            l[i] = s.getOrDefault<label>(names[i], 0);
        }
    };
    wordList typeNames(nt);
    forAll(types_, i)
    {
        typeNames[i] = types_[i].name();
    }
    readList("injected", typeNames, injected0_);
    readList("escaped", typeNames, escaped0_);
    readList("removed", typeNames, removed0_);

    // The saved parcels' type indices refer to the saved list of names
    const wordList saved(d.getOrDefault<wordList>("types", typeNames));
    typeMap_.setSize(saved.size());
    bool reordered = saved.size() != nt;
    forAll(saved, i)
    {
        typeMap_[i] = typeNames.find(saved[i]);
        if (typeMap_[i] < 0)
        {
            FatalIOErrorInFunction(ipeDict_)
                << "Cloud " << this->name() << " restarts from time "
                << this->db().time().timeName() << ", whose parcels include"
                << " particle type '" << saved[i] << "' (recorded in "
                << this->outputProperties().objectPath() << "), which "
                << ipeDict_.subDict("types").name() << " no longer defines"
                << " (defined: " << typeNames << ")" << exit(FatalIOError);
        }
        reordered = reordered || typeMap_[i] != i;
    }
    if (reordered)
    {
        Info<< "ipe: the particle types differ from those of time "
            << this->db().time().timeName() << " (";
        forAll(saved, i)
        {
            Info<< (i ? " " : "") << saved[i].c_str();
        }
        Info<< "): its parcels are mapped by name" << nl << endl;
    }
    readList
    (
        "escapedOnPatch",
        wordList(SubList<word>(this->mesh().boundaryMesh().names(), np)),
        escapedOnPatch0_
    );
}


template<class CloudType>
Foam::labelList Foam::EllipsoidCloud<CloudType>::total
(
    const labelList& base,
    const labelList& local
) const
{
    labelList t(local);
    Pstream::listCombineGather(t, plusEqOp<label>());
    Pstream::listCombineScatter(t);
    forAll(t, i)
    {
        t[i] += base[i];
    }
    return t;
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::writeCounts()
{
    dictionary& d = this->outputProperties().subDictOrAdd("ipe");
    const auto writeList =
        [&d](const word& key, const wordList& names, const labelList& l)
    {
        dictionary s;
        forAll(names, i)
        {
            s.add(names[i], l[i]);
        }
        d.set(key, s);
    };
    wordList typeNames(types_.size());
    forAll(types_, i)
    {
        typeNames[i] = types_[i].name();
    }
    d.set("types", typeNames);
    writeList("injected", typeNames, total(injected0_, injected_));
    writeList("escaped", typeNames, total(escaped0_, escaped_));
    writeList("removed", typeNames, total(removed0_, removed_));
    writeList
    (
        "escapedOnPatch",
        wordList
        (
            SubList<word>
            (
                this->mesh().boundaryMesh().names(),
                this->mesh().boundaryMesh().nNonProcessor()
            )
        ),
        total(escapedOnPatch0_, escapedOnPatch_)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::EllipsoidCloud<CloudType>::EllipsoidCloud
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu,
    const dimensionedVector& g,
    const bool frozenFlow,
    const bool readFields
)
:
    CloudType(preCheck(cloudName, rho.mesh()), rho, U, mu, g, false),
    ipeDict_(this->particleProperties().subDict("ipe")),
    types_(),
    autoModel_(false),
    autoTolerance_(0.01),
    releaseEveryType_(true),
    randomOrientation_(true),
    eulerAngles_(Zero),
    velocityFromFluid_(false),
    omegaFromFluid_(false),
    seed_(1),
    maxAge_(0),
    interception_(true),
    reportInterval_(1),
    frozenFlow_(frozenFlow),
    gradU_(),
    wallSearch_(),
    nearWall_(),
    dispersion_(nullptr),
    frozenTd_(),
    injecting_(nullptr),
    work_{0, 0, 0},
    stepsReported_(0),
    busiestSum_(0),
    allSum_(0)
{
    readSettings();
    readCounts();
    updateGradU();
    selectModels();

    if (this->solution().active())
    {
        checkSubModels();
        syncPointInterpolation();

        // One-way coupling: KinematicCloud's momentum sources stay zero, so
        // they are not written with every time (two vector fields' worth)
        this->UTrans().writeOpt() = IOobject::NO_WRITE;
        this->UCoeff().writeOpt() = IOobject::NO_WRITE;

        const bool nearWall =
            this->solution().interpolationSchemes().template getOrDefault<word>
            (
                this->U().name(), word::null
            ) == interpolationCellPointWall<vector>::typeName;
        if (nearWall)
        {
            nearWall_.reset(new ipeNearWall(this->mesh()));
            Info<< "ipe: U cellPointWall: near walls the wall-normal velocity"
                << " falls quadratically, within a band up to "
                << nearWall_().maxDelta() << " m thick (twice the wall cells'"
                << " centre distance)" << nl << endl;
        }
        if (interception_ || nearWall)
        {
            scalar reach = 0;
            for (const ipeParticleType& t : types_)
            {
                reach = max(reach, t.body().a[0]);
            }
            // The near-wall band's searches are bounded by the same cell
            // distances as the interception's
            const scalar searchReach =
                nearWall ? max(reach, nearWall_().maxDelta()) : reach;
            wallSearch_.reset(new ipeWallSearch(this->mesh(), searchReach));
            Info<< "ipe: wall search on " << wallSearch_().size()
                << " wall triangles, interception reach " << reach << " m"
                << nl << endl;
        }

        if (readFields)
        {
            parcelType::readFields(*this);
            this->deleteLostParticles();
            checkRestart();
        }
    }
}


template<class CloudType>
Foam::EllipsoidCloud<CloudType>::EllipsoidCloud
(
    EllipsoidCloud<CloudType>& c,
    const word& name
)
:
    CloudType(c, name),
    ipeDict_(c.ipeDict_),
    types_(c.types_),
    autoModel_(c.autoModel_),
    autoTolerance_(c.autoTolerance_),
    releaseEveryType_(c.releaseEveryType_),
    randomOrientation_(c.randomOrientation_),
    eulerAngles_(c.eulerAngles_),
    velocityFromFluid_(c.velocityFromFluid_),
    omegaFromFluid_(c.omegaFromFluid_),
    seed_(c.seed_),
    maxAge_(c.maxAge_),
    interception_(c.interception_),
    reportInterval_(c.reportInterval_),
    frozenFlow_(c.frozenFlow_),
    gradU_(new volTensorField(c.gradU())),
    wallSearch_(),
    nearWall_(),
    dispersion_(nullptr),
    frozenTd_(),
    injecting_(nullptr),
    injected0_(c.injected0_),
    escaped0_(c.escaped0_),
    removed0_(c.removed0_),
    injected_(c.injected_),
    escaped_(c.escaped_),
    removed_(c.removed_),
    escapedOnPatch0_(c.escapedOnPatch0_),
    escapedOnPatch_(c.escapedOnPatch_),
    work_(c.work_),
    stepsReported_(c.stepsReported_),
    busiestSum_(c.busiestSum_),
    allSum_(c.allSum_)
{}


template<class CloudType>
Foam::EllipsoidCloud<CloudType>::EllipsoidCloud
(
    const fvMesh& mesh,
    const word& name,
    const EllipsoidCloud<CloudType>& c
)
:
    CloudType(mesh, name, c),
    ipeDict_(c.ipeDict_),
    types_(c.types_),
    autoModel_(c.autoModel_),
    autoTolerance_(c.autoTolerance_),
    releaseEveryType_(c.releaseEveryType_),
    randomOrientation_(c.randomOrientation_),
    eulerAngles_(c.eulerAngles_),
    velocityFromFluid_(c.velocityFromFluid_),
    omegaFromFluid_(c.omegaFromFluid_),
    seed_(c.seed_),
    maxAge_(c.maxAge_),
    interception_(c.interception_),
    reportInterval_(c.reportInterval_),
    frozenFlow_(c.frozenFlow_),
    gradU_(),
    wallSearch_(),
    nearWall_(),
    dispersion_(nullptr),
    frozenTd_(),
    injecting_(nullptr),
    work_{0, 0, 0},
    stepsReported_(0),
    busiestSum_(0),
    allSum_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::checkParcelProperties
(
    parcelType& parcel,
    const scalar lagrangianDt,
    const bool fullyDescribed
)
{
    CloudType::checkParcelProperties(parcel, lagrangianDt, fullyDescribed);

    // A release point on a face between two cells: which of them it starts
    // in, and so the sub-steps and the fluid it samples, depends on how the
    // cells are split between processors (a face between two processors is
    // given to the higher one). In its tet (cell centre, face triangle) the
    // barycentric coordinate of the cell centre is then zero.
    if (parcel.coordinates()[0] < 1e-9)
    {
        // Pout: OpenFOAM prints warnings of the master processor only
        Pout<< "--> ipe warning: release position " << parcel.x0()
            << " lies on a face of cell " << parcel.cell() << ": the cell it"
            << " starts in, and so its path, may depend on the decomposition."
            << " Move it off the face (positions from ipeSeedPatch never lie"
            << " on faces)." << endl;
    }

    double q[4];
    if (randomOrientation_)
    {
        // A function of the release position alone, as the injection model
        // gave it (not the tracked position, whose last bits depend on the
        // mesh's tets): the same on any decomposition
        ipe_random_orientation(ipe_random_key(seed_, parcel.x0().cdata()), q);
    }
    else
    {
        ipe_quat_from_euler(eulerAngles_.x(), eulerAngles_.y(), eulerAngles_.z(), q);
    }

    const auto setType = [this, &q](parcelType& p, const label k)
    {
        const ipe_body& b = types_[k].body();
        p.ptype() = k;
        p.d() = b.d_eq;
        p.rho() = b.rho_p;
        p.nParticle() = 1;
        p.U() = Zero;
        p.omega() = Zero;
        p.fate() = parcelType::fNew; // velocities set on the first move
        for (label i = 0; i < 4; ++i)
        {
            p.q()[i] = q[i];
        }
        ++injected_[k];
    };

    setType(parcel, 0);
    // Only transient injection moves the parcel over the rest of the step
    // (InjectionModel::inject); injectSteadyState does not, and Cloud::move
    // must then move every parcel
    injecting_ = this->solution().transient() ? &parcel : nullptr;

    if (releaseEveryType_)
    {
        for (label k = 1; k < types_.size(); ++k)
        {
            parcelType* copy = new parcelType(parcel);
            copy->origId() = copy->getNewParticleID();
            setType(*copy, k);
            this->addParticle(copy);
        }
    }
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::evolve()
{
    if (this->solution().canEvolve())
    {
        updateGradU();
        dispersion_ = ipeDispersion::of(*this);
        if (this->solution().steadyState())
        {
            // Each steady-mode evolution tracks a fresh cloud to completion
            // and is then undone (KinematicCloud::restoreState)
            injected0_ = 0;
            escaped0_ = 0;
            removed0_ = 0;
            escapedOnPatch0_ = 0;
            injected_ = 0;
            escaped_ = 0;
            removed_ = 0;
            escapedOnPatch_ = 0;
            work_ = ipe_counters{0, 0, 0};
            stepsReported_ = 0;
        }
        if (frozenFlow_)
        {
            // The interpolators of a frozen field are built once
            if (!frozenTd_.valid())
            {
                frozenTd_.reset(new typename parcelType::trackingData(*this));
            }
            this->solve(*this, frozenTd_());
        }
        else
        {
            typename parcelType::trackingData td(*this);
            this->solve(*this, td);
        }
    }
}


template<class CloudType>
bool Foam::EllipsoidCloud<CloudType>::anyInFlight() const
{
    bool any = false;
    for (const parcelType& p : *this)
    {
        if (p.active())
        {
            any = true;
            break;
        }
    }
    return returnReduce(any, orOp<bool>());
}


template<class CloudType>
bool Foam::EllipsoidCloud<CloudType>::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    // writePrecision 6 (OpenFOAM's default) would move a restarted parcel
    // by 1e-6 of a cell and leave its quaternion non-unit to 1e-6
    const unsigned int prec0 = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(prec0, 17u));
    const bool ok = CloudType::writeObject(fmt, ver, cmp, valid);
    IOstream::defaultPrecision(prec0);
    return ok;
}


template<class CloudType>
bool Foam::EllipsoidCloud<CloudType>::injectionFinished(const scalar t) const
{
    for (const auto& inj : this->injectors())
    {
        if (t < inj.timeEnd())
        {
            return false;
        }
    }
    return true;
}


template<class CloudType>
template<class TrackCloudType>
void Foam::EllipsoidCloud<CloudType>::motion
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    injecting_ = nullptr;
    CloudType::motion(cloud, td);
}


template<class CloudType>
bool Foam::EllipsoidCloud<CloudType>::reportStep() const
{
    const Time& time = this->db().time();
    return
        reportInterval_ == 1
     || time.writeTime()
     || time.timeIndex() % reportInterval_ == 0
     || time.value() >= time.endTime().value() - 0.5*time.deltaTValue();
}


template<class CloudType>
template<class Call>
void Foam::EllipsoidCloud<CloudType>::onReportStepsOnly(const Call& call)
{
    // KinematicCloud's per-step lines ("Solving 3-D cloud" and a blank one),
    // flushed every flow step: in parallel each flush wakes mpirun, which
    // forwards the master's output and takes a core from the ranks (a quarter
    // of a 2-rank run's time on a 2-core machine, measured); kept to the
    // report steps
    const int level0 = messageStream::level;
    if (!reportStep())
    {
        messageStream::level = 0;
    }
    call();
    messageStream::level = level0;
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::preEvolve()
{
    onReportStepsOnly([this]() { CloudType::preEvolve(); });
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::postEvolve()
{
    onReportStepsOnly([this]() { CloudType::postEvolve(); });
}


template<class CloudType>
void Foam::EllipsoidCloud<CloudType>::info()
{
    if (!reportStep())
    {
        return;
    }

    CloudType::info();

    const label nt = types_.size();
    const label np = this->mesh().boundaryMesh().nNonProcessor(); // as readCounts
    labelList inFlight(nt, 0), impaction(nt, 0), interception(nt, 0);
    labelList depositedOnPatch(np, 0);
    for (const parcelType& p : *this)
    {
        switch (p.fate())
        {
            case parcelType::fImpaction:
                ++impaction[p.ptype()];
                ++depositedOnPatch[p.depositPatch()];
                break;
            case parcelType::fInterception:
                ++interception[p.ptype()];
                ++depositedOnPatch[p.depositPatch()];
                break;
            default:
                ++inFlight[p.ptype()];
        }
    }
    // One reduction for the whole report: every count, the integrator's work
    // and each processor's sub-steps of this step in one list (a collective
    // per list synchronised the processors a dozen times a step)
    const label nProcs = Pstream::nProcs();
    const label stepsNow = label(work_.steps) - stepsReported_;
    stepsReported_ = label(work_.steps);
    labelList all(7*nt + 2*np + 3 + nProcs, 0);
    {
        label k = 0;
        for (const labelList* l : {&inFlight, &impaction, &interception})
        {
            for (const label v : *l) all[k++] = v;
        }
        for (const label v : depositedOnPatch) all[k++] = v;
        for (const labelList* l : {&injected_, &escaped_, &removed_})
        {
            for (const label v : *l) all[k++] = v;
        }
        for (const label v : escapedOnPatch_) all[k++] = v;
        all[k++] = label(work_.steps);
        all[k++] = label(work_.rhs);
        all[k++] = label(work_.rejects);
        all[k + Pstream::myProcNo()] = stepsNow;
    }
    Pstream::listCombineGather(all, plusEqOp<label>());
    Pstream::listCombineScatter(all);
    label k = 0;
    const auto take = [&all, &k](labelList& l, const labelList& base)
    {
        forAll(l, i)
        {
            l[i] = base[i] + all[k++];
        }
    };
    const labelList zt(nt, 0), zp(np, 0);
    take(inFlight, zt);
    take(impaction, zt);
    take(interception, zt);
    take(depositedOnPatch, zp);
    labelList injected(nt), escaped(nt), removed(nt), escapedOnPatch(np);
    take(injected, injected0_);
    take(escaped, escaped0_);
    take(removed, removed0_);
    take(escapedOnPatch, escapedOnPatch0_);
    const label work[3] = {all[k], all[k + 1], all[k + 2]};
    const SubList<label> stepsOf(all, nProcs, k + 3);

    Info<< "    ipe: injected = in flight + deposited (impaction + interception)"
        << " + escaped + removed" << nl;
    forAll(types_, i)
    {
        const label deposited = impaction[i] + interception[i];
        Info<< "        " << types_[i].name() << ": " << injected[i] << " = "
            << inFlight[i] << " + " << deposited << " (" << impaction[i] << " + "
            << interception[i] << ") + " << escaped[i] << " + " << removed[i]
            << nl;
        if (injected[i] != inFlight[i] + deposited + escaped[i] + removed[i])
        {
            FatalErrorInFunction
                << "Particle accounting violated for type " << types_[i].name()
                << " of cloud " << this->name() << " at t = "
                << this->db().time().timeName() << ": injected " << injected[i]
                << " != in flight " << inFlight[i] << " + deposited " << deposited
                << " + escaped " << escaped[i] << " + removed " << removed[i]
                << ": " << injected[i] - (inFlight[i] + deposited + escaped[i] + removed[i])
                << " parcel(s) lost" << exit(FatalError);
        }
    }
    // Every patch a parcel can end on, zeros included (not the constraint
    // patches: empty, symmetry, cyclic, wedge)
    forAll(depositedOnPatch, patchi)
    {
        const polyPatch& pp = this->mesh().boundaryMesh()[patchi];
        if
        (
            depositedOnPatch[patchi] || escapedOnPatch[patchi]
         || !polyPatch::constraintType(pp.type())
        )
        {
            Info<< "        patch " << pp.name() << ": deposited "
                << depositedOnPatch[patchi] << ", escaped "
                << escapedOnPatch[patchi] << nl;
        }
    }

    // What OpenFOAM's own lines above count, with ipe's numbers beside them
    label releases = 0;
    for (const auto& inj : this->injectors())
    {
        releases += inj.parcelsAddedTotal();
    }
    Info<< "        OpenFOAM's counts above: 'parcels added' " << releases
        << " counts releases";
    if (releaseEveryType_ && nt > 1)
    {
        Info<< " (each released as one parcel of each of the " << nt
            << " types)";
    }
    Info<< ", 'stick' impaction only (the " << sum(interception)
        << " deposit(s) by interception touch no face)" << nl;
    Info<< "        integrator: " << work[0] << " sub-steps, " << work[1]
        << " rhs evaluations, " << work[2] << " rejections" << nl;
    if (Pstream::parRun())
    {
        // The step's sub-steps on the busiest processor against all: the
        // time loop waits for the busiest one at every step
        const label busiest = max(stepsOf), step = sum(stepsOf);
        busiestSum_ += busiest;
        allSum_ += step;
        Info<< "        load balance: " << step << " sub-steps this step, "
            << busiest << " on the busiest of " << nProcs
            << " processors; since the start " << allSum_ << " in all, "
            << busiestSum_ << " on the busiest: speed-up at most "
            << (busiestSum_ > 0 ? allSum_/busiestSum_ : scalar(1))
            << " from the particle work" << nl;
    }

    writeStatus(injected, inFlight, impaction, interception, escaped, removed);

    // Only when they are written: building the dictionaries every step cost
    // as much as the rest of this accounting
    if (this->db().time().writeTime())
    {
        writeCounts();
    }
}


// ************************************************************************* //
