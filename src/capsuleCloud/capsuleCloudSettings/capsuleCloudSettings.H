/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Class
    Foam::capsuleCloudSettings

Group
    grpCapsuleCloud

Description
    The settings of constant/capsuleProperties, read and checked in one
    place, with the conversion of the dimensionless moduli of each capsule:

        Ca = eta U/Es          U = velocityScale (gammaDot a, Ubar)
        CB = EB/(a^2 Es)       a = the reference shape's radius

    and the scales of the optional SI output: stress Es_SI/(Es length),
    tension Es_SI/Es, time (eta_SI length/Es_SI)/(eta/Es), with the first
    capsule's Es (docs/membrane.md).

    Keywords: see capsuleCloud.  Run-time selected models (timeScheme,
    ggem/localOperator, each capsule's law and referenceShape) read their
    own keywords from the same dictionaries.

SourceFiles
    capsuleCloudSettings.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleCloudSettings_H
#define capsuleCloudSettings_H

#include "dictionary.H"
#include "fvBoundaryMesh.H"
#include "capsule.H"
#include "PtrList.H"
#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class capsuleCloudSettings Declaration
\*---------------------------------------------------------------------------*/

class capsuleCloudSettings
{
public:

    //- Scales of the SI columns of the output
    struct unitsSI
    {
        bool active = false;
        scalar length = 1;      //!< metres per length unit
        scalar time = 1;        //!< seconds per time unit
        scalar stress = 1;      //!< pascals per unit of force density
        scalar tension = 1;     //!< N/m per unit of tension
    };


private:

    // Private Data

        //- The dictionary (constant/capsuleProperties)
        const dictionary& dict_;

        //- Viscosity eta
        scalar eta_;

        //- GGEM: screening alpha, regularisation xi, cut-off in units of
        //  1/alpha
        scalar alpha_, xi_, cutoffAlpha_;

        //- Other surfaces near a membrane get the plane layer's correction
        //  (with a local operator above first order)
        bool nearSurfaceCorrection_;

        //- In parallel, each capsule's own work on one rank
        bool distributeCapsules_;

        //- The patches through which capsules leave the domain (removed)
        wordList outlets_;

        //- Volume conservation
        capsule::volumeCorrectionType volumeCorrection_;

        //- Bound of the local area ratio
        scalar maxDilation_;

        //- Unbounded flow without the mesh and its velocity gradient
        bool freeSpace_;
        tensor backgroundGradient_;

        //- Output: plane of the Taylor parameter, U + u_l, SI scales
        vector flowDirection_, gradientDirection_;
        bool writeTotalVelocity_;
        unitsSI SI_;

        //- Fixed regularised point forces (validation)
        pointField fixedPoints_;
        vectorField fixedForces_;


public:

    // Constructors

        //- Read the settings from the dictionary, with viscosity eta
        capsuleCloudSettings(const dictionary& dict, const scalar eta);


    // Member Functions

        //- The dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        //- The ggem sub-dictionary (its localOperator keywords)
        const dictionary& ggemDict() const
        {
            return dict_.subDict("ggem");
        }

        scalar alpha() const
        {
            return alpha_;
        }

        scalar xi() const
        {
            return xi_;
        }

        //- Cut-off radius in units of 1/alpha
        scalar cutoffAlpha() const
        {
            return cutoffAlpha_;
        }

        capsule::volumeCorrectionType volumeCorrection() const
        {
            return volumeCorrection_;
        }

        scalar maxDilation() const
        {
            return maxDilation_;
        }

        bool freeSpace() const
        {
            return freeSpace_;
        }

        bool nearSurfaceCorrection() const
        {
            return nearSurfaceCorrection_;
        }

        bool distributeCapsules() const
        {
            return distributeCapsules_;
        }

        const wordList& outlets() const
        {
            return outlets_;
        }

        const tensor& backgroundGradient() const
        {
            return backgroundGradient_;
        }

        const vector& flowDirection() const
        {
            return flowDirection_;
        }

        const vector& gradientDirection() const
        {
            return gradientDirection_;
        }

        bool writeTotalVelocity() const
        {
            return writeTotalVelocity_;
        }

        const pointField& fixedPoints() const
        {
            return fixedPoints_;
        }

        const vectorField& fixedForces() const
        {
            return fixedForces_;
        }

        //- The capsules of the dictionary, at their initial shapes
        PtrList<capsule> newCapsules() const;

        //- The index of the non-coupled patch 'name' of the mesh, given by
        //  'keyword' of dict; a fatal error naming the valid patches if
        //  there is none (outlets, release/patch)
        static label openPatch
        (
            const fvBoundaryMesh& bm,
            const word& name,
            const dictionary& dict,
            const word& keyword
        );

        //- The membrane of one capsule dictionary (Ca, CB converted; the
        //  capsules' and the release template's)
        autoPtr<capsuleMembrane> newMembrane
        (
            const word& name,
            const dictionary& capsuleDict
        ) const;

        //- One capsule from its dictionary (the capsules' and the release
        //  template's): membrane, imposed force, viscosityRatio
        autoPtr<capsule> newCapsule
        (
            const word& name,
            const dictionary& capsuleDict
        ) const;

        //- The SI scales, with the first capsule's Es (inactive without
        //  an SI dictionary or capsules)
        unitsSI SI(const PtrList<capsule>& capsules) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
