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

#include "membraneVTKWriter.H"
#include "OSspecific.H"

#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // Write text to path through a temporary file and a rename, so that a
    // reader never sees a half-written file
    void atomicWrite(const Foam::fileName& path, const std::string& text)
    {
        const Foam::fileName tmp(path + ".tmp");
        {
            std::ofstream os(tmp.c_str());
            os << text;
            if (!os.good())
            {
                FatalErrorInFunction
                    << "cannot write " << tmp << Foam::exit(Foam::FatalError);
            }
        }
        if (!Foam::mv(tmp, path))
        {
            FatalErrorInFunction
                << "cannot rename " << tmp << " to " << path
                << Foam::exit(Foam::FatalError);
        }
    }

    void writeScalars
    (
        std::ostringstream& os,
        const char* name,
        const std::vector<Foam::scalar>& v,
        const int nLat,
        const int nLon
    )
    {
        Foam::scalar n = 0, s = 0;
        for (int j = 0; j < nLon; ++j)
        {
            n += v[j];
            s += v[(nLat - 1)*nLon + j];
        }
        os << "        <DataArray type=\"Float64\" Name=\"" << name
           << "\" format=\"ascii\">\n";
        for (const Foam::scalar x : v)
        {
            os << x << '\n';
        }
        os << n/nLon << '\n' << s/nLon << '\n';
        os << "        </DataArray>\n";
    }

    void writeVectors
    (
        std::ostringstream& os,
        const char* name,
        const std::vector<Foam::vector>& v,
        const int nLat,
        const int nLon,
        const bool unit = false
    )
    {
        // At the poles: the mean of the nearest ring (unit vectors: its
        // direction)
        Foam::vector n(Foam::Zero), s(Foam::Zero);
        for (int j = 0; j < nLon; ++j)
        {
            n += v[j];
            s += v[(nLat - 1)*nLon + j];
        }
        n /= nLon;
        s /= nLon;
        if (unit)
        {
            n /= Foam::mag(n);
            s /= Foam::mag(s);
        }
        os << "        <DataArray type=\"Float64\" Name=\"" << name
           << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const Foam::vector& x : v)
        {
            os << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
        }
        os << n.x() << ' ' << n.y() << ' ' << n.z() << '\n'
           << s.x() << ' ' << s.y() << ' ' << s.z() << '\n';
        os << "        </DataArray>\n";
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneVTKWriter::membraneVTKWriter(const fileName& seriesFile)
:
    seriesFile_(seriesFile),
    entries_()
{
    // Pick up the entries of an earlier run (restart)
    std::ifstream is(seriesFile_.c_str());
    if (is.good())
    {
        std::stringstream buf;
        buf << is.rdbuf();
        const std::string text = buf.str();
        const std::regex entry
        (
            "\\{\\s*\"name\"\\s*:\\s*\"([^\"]+)\"\\s*,\\s*\"time\"\\s*:\\s*([^ }]+)\\s*\\}"
        );
        for
        (
            std::sregex_iterator it(text.begin(), text.end(), entry), end;
            it != end;
            ++it
        )
        {
            entries_.append
            (
                Tuple2<fileName, scalar>((*it)[1].str(), std::stod((*it)[2].str()))
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneVTKWriter::write
(
    const capsuleMembrane& membrane,
    const fileName& vtpFile,
    const scalar time
)
{
    const sphericalHarmonicTransform& F = membrane.fineTransform();
    const int nLat = F.nLat();
    const int nLon = F.nLon();
    const int np = F.nPoints();

    // Positions on the fine grid and at the poles
    const std::vector<double>& c = membrane.coefficients();
    const label N = membrane.N();
    std::vector<double> X(3*np);
    F.synthesise(c.data(), X.data(), 3, N);
    double north[3], south[3];
    F.poleValues(c.data(), north, south, 3, N);

    const capsuleMembrane::surfaceFields fld(membrane.fineFields());
    const bool haveFields = (int(fld.T1.size()) == np);

    std::ostringstream os;
    os << std::setprecision(10);

    const int nTri = 2*nLon*(nLat - 1) + 2*nLon;

    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n"
        << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
        << time << "</DataArray>\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << np + 2 << "\" NumberOfPolys=\""
        << nTri << "\">\n"
        << "      <Points>\n"
        << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (int p = 0; p < np; ++p)
    {
        os << X[p] << ' ' << X[np + p] << ' ' << X[2*np + p] << '\n';
    }
    os  << north[0] << ' ' << north[1] << ' ' << north[2] << '\n'
        << south[0] << ' ' << south[1] << ' ' << south[2] << '\n'
        << "        </DataArray>\n"
        << "      </Points>\n";

    if (haveFields)
    {
        os << "      <PointData Scalars=\"tension1\" Vectors=\"forceDensity\">\n";
        writeVectors(os, "forceDensity", fld.force, nLat, nLon);
        writeScalars(os, "tension1", fld.T1, nLat, nLon);
        writeScalars(os, "tension2", fld.T2, nLat, nLon);
        writeScalars(os, "dilation", fld.dilation, nLat, nLon);
        writeScalars(os, "meanCurvature", fld.meanCurvature, nLat, nLon);
        writeVectors(os, "normal", fld.normal, nLat, nLon, true);
        os << "      </PointData>\n";
    }

    // Triangles: outward orientation (theta, then phi, is right-handed
    // about the outward normal)
    const int northPole = np;
    const int southPole = np + 1;
    os  << "      <Polys>\n"
        << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (int j = 0; j < nLon; ++j)
    {
        const int jn = (j + 1) % nLon;
        os << northPole << ' ' << j << ' ' << jn << '\n';
    }
    for (int i = 0; i < nLat - 1; ++i)
    {
        for (int j = 0; j < nLon; ++j)
        {
            const int jn = (j + 1) % nLon;
            const int a = i*nLon + j, b = i*nLon + jn;
            const int cc = (i + 1)*nLon + j, d = (i + 1)*nLon + jn;
            os << a << ' ' << cc << ' ' << d << '\n'
               << a << ' ' << d << ' ' << b << '\n';
        }
    }
    for (int j = 0; j < nLon; ++j)
    {
        const int jn = (j + 1) % nLon;
        os << southPole << ' ' << (nLat - 1)*nLon + jn << ' '
           << (nLat - 1)*nLon + j << '\n';
    }
    os  << "        </DataArray>\n"
        << "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (int t = 1; t <= nTri; ++t)
    {
        os << 3*t << '\n';
    }
    os  << "        </DataArray>\n"
        << "      </Polys>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";

    mkDir(vtpFile.path());
    atomicWrite(vtpFile, os.str());
}


void Foam::membraneVTKWriter::append
(
    const capsuleMembrane& membrane,
    const word& name,
    const scalar time
)
{
    const fileName vtp(name + ".vtp");
    write(membrane, seriesFile_.path()/vtp, time);

    // Drop entries at or after this time (a restart rewrites them)
    DynamicList<Tuple2<fileName, scalar>> kept;
    for (const auto& e : entries_)
    {
        if (e.second() < time - SMALL*max(mag(time), 1))
        {
            kept.append(e);
        }
    }
    kept.append(Tuple2<fileName, scalar>(vtp, time));
    entries_.transfer(kept);

    std::ostringstream os;
    os << std::setprecision(12);
    os << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    forAll(entries_, i)
    {
        os << "    { \"name\" : \"" << entries_[i].first().c_str()
           << "\", \"time\" : " << entries_[i].second() << " }"
           << (i + 1 < entries_.size() ? ",\n" : "\n");
    }
    os << "  ]\n}\n";

    mkDir(seriesFile_.path());
    atomicWrite(seriesFile_, os.str());
}


// ************************************************************************* //
