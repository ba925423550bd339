/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "suspensionStress.H"
#include "capsuleCloud.H"
#include "stresslet.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(suspensionStress, 0);
    addToRunTimeSelectionTable(functionObject, suspensionStress, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::suspensionStress::suspensionStress
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name),
    shearRate_(1),
    volume_(-1),
    lastIndex_(-1)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::suspensionStress::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    shearRate_ = dict.get<scalar>("shearRate");
    volume_ = dict.getOrDefault<scalar>("volume", -1);
    if (shearRate_ == 0)
    {
        FatalIOErrorInFunction(dict)
            << "shearRate must not be zero" << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::suspensionStress::execute()
{
    if (time_.timeIndex() == lastIndex_)
    {
        return true;
    }
    lastIndex_ = time_.timeIndex();

    const capsuleCloud* cloud = capsuleCloud::find(mesh_);
    if (!cloud || !cloud->moving())
    {
        return true;
    }

    const scalar V = volume_ > 0 ? volume_ : gSum(mesh_.V());

    // The stresslets in the shear plane's axes
    const capsuleCloudSettings& s = cloud->settings();
    const vector e1(normalised(s.flowDirection()));
    const vector e2(normalised(s.gradientDirection()));
    const vector e3(e1 ^ e2);

    const capsuleQuantities::stresslet stressletOf((dictionary()));
    symmTensor sum(Zero);
    scalar Vc = 0;
    DynamicList<scalar> row;
    for (const capsule& c : cloud->capsules())
    {
        row.clear();
        stressletOf.values(*cloud, c, row);
        sum += symmTensor(row[0], row[1], row[2], row[3], row[4], row[5]);
        Vc += c.membrane().measures().volume;
    }
    const symmTensor Sigma(sum/V);
    const scalar s11 = e1 & Sigma & e1;
    const scalar s22 = e2 & Sigma & e2;
    const scalar s33 = e3 & Sigma & e3;
    const scalar s12 = e1 & Sigma & e2;
    const scalar eta = cloud->viscosity();

    if (Pstream::master())
    {
        if (!filePtr_.valid())
        {
            filePtr_ = createFile("suspensionStress");
            OFstream& os = filePtr_();
            os.unsetf(std::ios_base::floatfield);
            os.width(0);
            os.precision(10);
            os  << "# particle stress Sigma = sum S_k/V of " << cloud->capsules().size()
                << " capsules, V = " << V << ", gammaDot = " << shearRate_
                << ", eta = " << eta << "; 1: " << e1 << ", 2: " << e2 << nl
                << "# Time phi etaRelative N1 N2 Sigma12 Sigma11 Sigma22 Sigma33"
                << endl;
        }
        filePtr_()
            << time_.value() << ' ' << Vc/V << ' '
            << 1 + s12/(eta*shearRate_) << ' ' << s11 - s22 << ' '
            << s22 - s33 << ' ' << s12 << ' ' << s11 << ' ' << s22 << ' '
            << s33 << endl;
    }

    return true;
}


bool Foam::functionObjects::suspensionStress::write()
{
    return true;
}


// ************************************************************************* //
