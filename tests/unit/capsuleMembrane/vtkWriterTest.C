/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: VTK polydata output of a membrane
\*---------------------------------------------------------------------------*/

#include <cstdlib>
#include "catch2/catch.hpp"
#include "membraneVTKWriter.H"
#include "neoHookean.H"
#include "sphere.H"
#include "ellipsoid.H"
#include "OSspecific.H"

#include <fstream>
#include <regex>
#include <sstream>

using namespace Foam;

namespace
{
    std::string slurp(const fileName& f)
    {
        std::ifstream is(f.c_str());
        std::stringstream ss;
        ss << is.rdbuf();
        return ss.str();
    }

    // Numbers of the first DataArray at or after the text 'key'
    std::vector<double> dataArray(const std::string& xml, const std::string& key)
    {
        size_t i = xml.find(key);
        if (i == std::string::npos)
        {
            return {};
        }
        // the key is inside a DataArray tag, or the array follows it
        const size_t tag = xml.rfind('<', i);
        i = (xml.compare(tag, 10, "<DataArray") == 0)
          ? tag : xml.find("<DataArray", i);
        const size_t b = xml.find('>', i) + 1;
        const size_t e = xml.find("</DataArray>", b);
        std::stringstream ss(xml.substr(b, e - b));
        std::vector<double> v;
        double x;
        while (ss >> x)
        {
            v.push_back(x);
        }
        return v;
    }
}


TEST_CASE("VTK polydata of a membrane: counts, closed outward "
          "triangulation, point data, series file", "[output]")
{
    // A fresh temporary folder, removed however the test ends
    std::string pattern =
        (getEnv("TMPDIR").empty() ? std::string("/tmp") : getEnv("TMPDIR"))
      + "/vtkWriterTest.XXXXXX";
    REQUIRE(::mkdtemp(&pattern[0]) != nullptr);
    const fileName dir(pattern);
    struct removeOnExit
    {
        fileName d;
        ~removeOnExit() { rmDir(d); }
    } cleanup{dir};

    const membraneLaws::neoHookean law(1);
    const referenceShapes::sphere ref(1);
    const referenceShapes::ellipsoid shape(vector(1.3, 0.9, 0.8));
    capsuleMembrane cm(8, 16, law, 0.01, ref, Zero);
    const capsuleMembrane shaped(8, 16, law, 0.01, shape, Zero);
    cm.setCoefficients(shaped.coefficients());
    cm.computeForces();

    membraneVTKWriter series(dir/"capsule0.vtp.series");
    series.append(cm, "capsule0_0", 0.0);
    series.append(cm, "capsule0_1", 0.5);

    const std::string xml = slurp(dir/"capsule0_1.vtp");
    REQUIRE(!xml.empty());
    CHECK(xml.find("nan") == std::string::npos);

    const int np = 16*32 + 2;
    CHECK(xml.find("NumberOfPoints=\"" + std::to_string(np) + "\"") != std::string::npos);

    const std::vector<double> X = dataArray(xml, "<Points>");
    const std::vector<double> conn = dataArray(xml, "Name=\"connectivity\"");
    REQUIRE(int(X.size()) == 3*np);
    REQUIRE(conn.size() % 3 == 0);

    // Signed volume of the triangulation: positive (outward) and close to
    // the spectral volume; every edge shared by exactly two triangles
    double V = 0;
    std::map<std::pair<int, int>, int> edges;
    for (size_t t = 0; t < conn.size(); t += 3)
    {
        const int a = int(conn[t]), b = int(conn[t + 1]), c = int(conn[t + 2]);
        const vector pa(X[3*a], X[3*a + 1], X[3*a + 2]);
        const vector pb(X[3*b], X[3*b + 1], X[3*b + 2]);
        const vector pc(X[3*c], X[3*c + 1], X[3*c + 2]);
        V += (pa & (pb ^ pc))/6;
        for (const auto& e : {std::make_pair(a, b), std::make_pair(b, c), std::make_pair(c, a)})
        {
            ++edges[std::minmax(e.first, e.second)];
        }
    }
    const double Vspectral = cm.geometry().volume();
    CHECK(V > 0);
    CHECK(std::abs(V - Vspectral) < 0.02*Vspectral);
    bool closed = true;
    for (const auto& e : edges)
    {
        closed = closed && e.second == 2;
    }
    CHECK(closed);

    // Point data present with one value per point
    for (const char* name : {"tension1", "tension2", "dilation", "meanCurvature"})
    {
        CHECK(int(dataArray(xml, std::string("Name=\"") + name + "\"").size()) == np);
    }
    CHECK(int(dataArray(xml, "Name=\"forceDensity\"").size()) == 3*np);

    // The normals: the ellipsoid's (x/a^2, y/b^2, z/c^2) direction at every
    // point, the poles included (the shape is of degree 1, exact at N 8)
    const std::vector<double> nrm = dataArray(xml, "Name=\"normal\"");
    REQUIRE(int(nrm.size()) == 3*np);
    double normalError = 0;
    for (int p = 0; p < np; ++p)
    {
        vector exact(X[3*p]/sqr(1.3), X[3*p + 1]/sqr(0.9), X[3*p + 2]/sqr(0.8));
        exact /= mag(exact);
        const vector n(nrm[3*p], nrm[3*p + 1], nrm[3*p + 2]);
        normalError = std::max(normalError, mag(n - exact));
    }
    CHECK(normalError < 1e-8);

    // The series lists both files; a new writer (restart) picks them up and
    // replaces the entries from the restart time on
    const std::string js = slurp(dir/"capsule0.vtp.series");
    CHECK(js.find("capsule0_0.vtp") != std::string::npos);
    CHECK(js.find("capsule0_1.vtp") != std::string::npos);

    membraneVTKWriter restarted(dir/"capsule0.vtp.series");
    CHECK(restarted.entries().size() == 2);
    restarted.append(cm, "capsule0_1b", 0.5);
    CHECK(restarted.entries().size() == 2);
    CHECK(restarted.entries().last().first() == "capsule0_1b.vtp");
}


// ************************************************************************* //
