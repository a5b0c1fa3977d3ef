// A frame written and read back with VTK's own reader: every array, every value.

#include <gtest/gtest.h>

#include <cmath>

#include "TestCase.hpp"
#include "io/VtuWriter.hpp"

#ifdef MPS_WITH_VTK
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#endif

using namespace mps;

namespace {

Particles sampleParticles() {
    Particles p;
    p.dimensions = 3;
    for (int i = 0; i < 257; ++i) {
        p.add(0.1 * i + 1e-13, -0.02 * i, 1.0 / (i + 1), static_cast<ParticleType>(i % 3), -1);
        p.u[i] = std::sin(i);
        p.v[i] = -i * 1e-3;
        p.w[i] = 1e-300 * i;
        p.p[i] = 1000.0 / 3.0 * i;
        p.n[i] = 0.5 + 1e-12 * i;
        p.surface[i] = i % 2;
        p.id[i] = 1000 - i;
    }
    return p;
}

#ifdef MPS_WITH_VTK
void expectRoundTrip(const std::filesystem::path& file, const Particles& p) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    const vtkIdType n = static_cast<vtkIdType>(p.size());
    ASSERT_EQ(grid->GetNumberOfPoints(), n);
    ASSERT_EQ(grid->GetNumberOfCells(), n);  // one vertex cell per particle, or ParaView draws nothing
    for (vtkIdType i = 0; i < n; ++i) ASSERT_EQ(grid->GetCellType(i), VTK_VERTEX);
    vtkPointData* data = grid->GetPointData();
    auto array = [&](const char* name, int components) {
        vtkDataArray* a = data->GetArray(name);
        EXPECT_NE(a, nullptr) << name;
        if (a) {
            EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
        }
        return a;
    };
    vtkDataArray *pa = array("p", 1), *U = array("U", 3), *type = array("type", 1), *nd = array("n", 1),
                 *surface = array("surface", 1), *id = array("id", 1);
    ASSERT_TRUE(pa && U && type && nd && surface && id);
    for (vtkIdType i = 0; i < n; ++i) {
        double x[3];
        grid->GetPoint(i, x);
        EXPECT_EQ(x[0], p.x[i]);
        EXPECT_EQ(x[1], p.y[i]);
        EXPECT_EQ(x[2], p.z[i]);
        EXPECT_EQ(pa->GetComponent(i, 0), p.p[i]);
        EXPECT_EQ(U->GetComponent(i, 0), p.u[i]);
        EXPECT_EQ(U->GetComponent(i, 1), p.v[i]);
        EXPECT_EQ(U->GetComponent(i, 2), p.w[i]);
        EXPECT_EQ(type->GetComponent(i, 0), p.type[i]);
        EXPECT_EQ(nd->GetComponent(i, 0), p.n[i]);
        EXPECT_EQ(surface->GetComponent(i, 0), p.surface[i]);
        EXPECT_EQ(id->GetComponent(i, 0), p.id[i]);
    }
}
#endif

}  // namespace

class VtuRoundTrip : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(VtuRoundTrip, EveryArrayReadsBackExactly) {
#ifndef MPS_WITH_VTK
    GTEST_SKIP() << "built without VTK: no reader to check against";
#else
    const auto [builtin, binary] = GetParam();
    const Particles p = sampleParticles();
    auto dir =
        test::freshDir(std::string("vtu-") + (builtin ? "builtin-" : "vtk-") + (binary ? "binary" : "ascii"));
    const auto file = dir / "frame.vtu";
    if (builtin)
        writeVtuBuiltin(file, p, binary);
    else
        writeVtu(file, p, binary);
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
    expectRoundTrip(file, p);
#endif
}

INSTANTIATE_TEST_SUITE_P(WritersAndFormats, VtuRoundTrip,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()));

TEST(Vtu, BuiltinBinaryFileIsAppendedRaw) {
    const auto dir = test::freshDir("vtu-builtin-header");
    writeVtuBuiltin(dir / "f.vtu", sampleParticles(), true);
    const std::string text = test::readText(dir / "f.vtu");
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_NE(text.find("NumberOfPoints=\"257\" NumberOfCells=\"257\""), std::string::npos);
}
