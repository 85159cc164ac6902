/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ipe: inhomogeneous prolate ellipsoids for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           | SPDX-License-Identifier: GPL-3.0-or-later
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/

#include "ipeCloudAccounting.H"
#include "ipeCloudSettings.H"
#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "OStringStream.H"
#include "stringOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ipeCloudAccounting::ipeCloudAccounting
(
    const word& cloudName,
    const ipeCloudSettings& settings,
    const polyBoundaryMesh& patches,
    const IOdictionary& outputProperties,
    const word& timeName
)
:
    typeNames_(settings.typeNames()),
    patchNames_(SubList<word>(patches.names(), patches.nNonProcessor())),
    typeProperties_(settings.dict().subDict("types")),
    injected0_(typeNames_.size(), 0),
    escaped0_(typeNames_.size(), 0),
    removed0_(typeNames_.size(), 0),
    escapedOnPatch0_(patchNames_.size(), 0),
    injected_(typeNames_.size(), 0),
    escaped_(typeNames_.size(), 0),
    removed_(typeNames_.size(), 0),
    escapedOnPatch_(patchNames_.size(), 0),
    typeMap_(),
    work_{},
    reHist_(IPE_RE_BINS*typeNames_.size(), 0),
    reMax_(typeNames_.size(), scalar(0)),
    reWarned_(typeNames_.size(), false),
    stepsReported_(0),
    busiestSum_(0),
    allSum_(0)
{
    const dictionary& d = outputProperties.subOrEmptyDict("ipe");
    const auto readList = [&d](const word& key, const wordList& names, labelList& l)
    {
        const dictionary& s = d.subOrEmptyDict(key);
        forAll(names, i)
        {
            l[i] = s.getOrDefault<label>(names[i], 0);
        }
    };
    readList("injected", typeNames_, injected0_);
    readList("escaped", typeNames_, escaped0_);
    readList("removed", typeNames_, removed0_);
    readList("escapedOnPatch", patchNames_, escapedOnPatch0_);

    // Re_p since the run's start: the recorded totals on the master, so that
    // the sum over the processors continues them
    const dictionary& re = d.subOrEmptyDict("reynolds");
    forAll(typeNames_, i)
    {
        const dictionary& t = re.subOrEmptyDict(typeNames_[i]);
        const labelList h(t.getOrDefault<labelList>("histogram", labelList()));
        if (Pstream::master() && h.size() == IPE_RE_BINS)
        {
            forAll(h, k)
            {
                reHist_[i*IPE_RE_BINS + k] = h[k];
            }
            reMax_[i] = t.get<scalar>("max");
        }
        // Warned of once per run, not once per restart
        reWarned_[i] = t.getOrDefault<bool>("warned", false);
    }

    // The saved parcels' type indices refer to the saved list of names
    const dictionary& ipeDict = settings.dict();
    const wordList saved(d.getOrDefault<wordList>("types", typeNames_));
    typeMap_.setSize(saved.size());
    bool reordered = saved.size() != typeNames_.size();
    forAll(saved, i)
    {
        typeMap_[i] = typeNames_.find(saved[i]);
        if (typeMap_[i] < 0)
        {
            FatalIOErrorInFunction(ipeDict)
                << "Cloud " << cloudName << " restarts from time "
                << timeName << ", whose parcels include"
                << " particle type '" << saved[i] << "' (recorded in "
                << outputProperties.objectPath() << "), which "
                << ipeDict.subDict("types").name() << " no longer defines"
                << " (defined: " << typeNames_ << ")" << exit(FatalIOError);
        }
        reordered = reordered || typeMap_[i] != i;
    }
    if (reordered)
    {
        Info<< "ipe: the particle types differ from those of time "
            << timeName << " (";
        forAll(saved, i)
        {
            Info<< (i ? " " : "") << saved[i].c_str();
        }
        Info<< "): its parcels are mapped by name" << nl << endl;
    }

    // A type defined differently from the time the run restarts from: its
    // parcels continue with the new properties
    const dictionary& recorded = d.subOrEmptyDict("typeProperties");
    for (const word& name : typeNames_)
    {
        if (!recorded.found(name))
        {
            continue; // not recorded (a new type, or an older time)
        }
        if (recorded.get<string>(name) != canonical(typeProperties_.subDict(name)))
        {
            WarningInFunction
                << "Cloud " << cloudName << ": particle type '" << name
                << "' in " << typeProperties_.name() << " differs from the"
                << " type recorded with time " << timeName << " ("
                << outputProperties.objectPath() << "): its parcels continue"
                << " with the new properties. Recorded: "
                << recorded.get<string>(name).c_str() << "; now: "
                << canonical(typeProperties_.subDict(name)).c_str() << endl;
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ipeCloudAccounting::sumOverProcessors
(
    std::initializer_list<labelList*> lists
)
{
    label n = 0;
    for (const labelList* l : lists)
    {
        n += l->size();
    }
    labelList all(n);
    label k = 0;
    for (const labelList* l : lists)
    {
        for (const label v : *l)
        {
            all[k++] = v;
        }
    }
    Pstream::listCombineGather(all, plusEqOp<label>());
    Pstream::listCombineScatter(all);
    k = 0;
    for (labelList* l : lists)
    {
        for (label& v : *l)
        {
            v = all[k++];
        }
    }
}


Foam::string Foam::ipeCloudAccounting::canonical(const dictionary& dict)
{
    // Every number with all the digits of a double (the output properties
    // are written at writePrecision), on one line
    OStringStream os;
    os.precision(17);
    for (const entry& e : dict)
    {
        os << e;
    }
    string s(os.str());
    s.replaceAll("\n", " ");
    s.removeRepeated(' ');
    return stringOps::trim(s);
}


void Foam::ipeCloudAccounting::reportReynolds
(
    const word& cloudName,
    const labelList& hist
)
{
    scalarList reMax(reMax_);
    Pstream::listCombineGather(reMax, maxEqOp<scalar>());
    Pstream::listCombineScatter(reMax);

    // 4 digits: a parcel crossing to another processor splits a sub-step,
    // so the counts (not the maximum) differ by a few in parallel; the
    // printed figures do not
    const auto fmt = [](const scalar x) { return word::printf("%.4g", x); };
    const label one = ipe_scales_reynolds_bin(1);
    boolList warn(typeNames_.size(), false);
    scalarList percent(typeNames_.size(), scalar(0));
    forAll(typeNames_, i)
    {
        long h[IPE_RE_BINS];
        long n = 0, above = 0;
        for (label k = 0; k < IPE_RE_BINS; ++k)
        {
            h[k] = hist[i*IPE_RE_BINS + k];
            n += h[k];
            above += k >= one ? h[k] : 0;
        }
        if (n == 0)
        {
            continue;
        }
        const scalar p99 = ipe_scales_reynolds_quantile(h, reMax[i], 0.99);
        const scalar frac = scalar(above)/scalar(n);
        Info<< "        Re_p " << typeNames_[i] << ": max " << fmt(reMax[i])
            << ", 99th percentile <= " << fmt(p99) << ", " << fmt(100*frac)
            << " % of sub-steps at Re_p >= 1" << nl;
        warn[i] = frac > 0.01 && !reWarned_[i];
        percent[i] = 100*frac;
    }
    // After the report's lines
    forAll(typeNames_, i)
    {
        if (warn[i])
        {
            reWarned_[i] = true;
            WarningInFunction
                << "Cloud " << cloudName << ", particle type " << typeNames_[i]
                << ": " << label(percent[i] + 0.5) << " % of its sub-steps"
                << " have a particle Reynolds number"
                << " Re_p = rho |u - v| d_eq / mu >= 1 (max " << fmt(reMax[i])
                << "): the drag is Stokes drag (creeping flow, Re_p << 1),"
                << " which underestimates it there (by 15 % at Re_p = 1, by"
                << " a factor 1.7 at 10, Schiller-Naumann). See doc/model.md"
                << " section 3" << endl;
        }
    }
}


void Foam::ipeCloudAccounting::writeStatus
(
    const Time& time,
    const word& cloudName,
    const bool steady,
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
    const fileName dir(time.globalPath()/"postProcessing"/cloudName);
    mkDir(dir);
    OFstream os(dir/"status");
    os  << "time " << time.timeName() << " timeIndex " << time.timeIndex()
        << " mode " << (steady ? "steady" : "transient")
        << " injected " << nInj << " inFlight " << nFl << " deposited "
        << nImp + nInt << " impaction " << nImp << " interception " << nInt
        << " escaped " << nEsc << " removed " << nRem << " identity "
        << (nInj == nFl + nImp + nInt + nEsc + nRem ? "ok" : "violated") << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ipeCloudAccounting::reset()
{
    for
    (
        labelList* l :
        {
            &injected0_, &escaped0_, &removed0_, &escapedOnPatch0_,
            &injected_, &escaped_, &removed_, &escapedOnPatch_
        }
    )
    {
        *l = 0;
    }
    work_ = ipe_counters{};
    reHist_ = 0;
    reMax_ = 0;
    stepsReported_ = 0;
}


void Foam::ipeCloudAccounting::writeCounts(dictionary& outputProperties) const
{
    labelList injected(injected_), escaped(escaped_), removed(removed_);
    labelList escapedOnPatch(escapedOnPatch_);
    labelList reHist(reHist_);
    sumOverProcessors({&injected, &escaped, &removed, &escapedOnPatch, &reHist});
    scalarList reMax(reMax_);
    Pstream::listCombineGather(reMax, maxEqOp<scalar>());
    Pstream::listCombineScatter(reMax);

    dictionary& d = outputProperties.subDictOrAdd("ipe");
    const auto writeList = [&d]
    (
        const word& key,
        const wordList& names,
        const labelList& base,
        const labelList& l
    )
    {
        dictionary s;
        forAll(names, i)
        {
            s.add(names[i], base[i] + l[i]);
        }
        d.set(key, s);
    };
    d.set("types", typeNames_);
    dictionary props;
    for (const word& name : typeNames_)
    {
        props.add(name, canonical(typeProperties_.subDict(name)));
    }
    d.set("typeProperties", props);
    writeList("injected", typeNames_, injected0_, injected);
    writeList("escaped", typeNames_, escaped0_, escaped);
    writeList("removed", typeNames_, removed0_, removed);
    writeList("escapedOnPatch", patchNames_, escapedOnPatch0_, escapedOnPatch);
    dictionary re;
    forAll(typeNames_, i)
    {
        dictionary t;
        t.add("max", reMax[i]);
        t.add("warned", bool(reWarned_[i]));
        t.add("histogram", labelList(SubList<label>(reHist, IPE_RE_BINS, i*IPE_RE_BINS)));
        re.add(typeNames_[i], t);
    }
    d.set("reynolds", re);
}


// ************************************************************************* //
