// The .vtu writer through VTK's own XML writer.

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <stdexcept>

#include "io/VtuWriter.hpp"

namespace mps {

namespace {

template <class VtkArray, class T>
void addArray(vtkUnstructuredGrid* grid, const char* name, const std::vector<T>& values) {
    vtkNew<VtkArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    grid->GetPointData()->AddArray(array);
}

}  // namespace

void writeVtuWithVtk(const std::filesystem::path& path, const Particles& s, bool binary) {
    const vtkIdType n = static_cast<vtkIdType>(s.size());
    vtkNew<vtkUnstructuredGrid> grid;

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, s.x[i], s.y[i], s.z[i]);
    grid->SetPoints(points);

    // One vertex cell per particle: points without cells draw nothing in ParaView.
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
    for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    grid->SetCells(VTK_VERTEX, cells);

    addArray<vtkDoubleArray>(grid, "p", s.p);
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("U");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) velocity->SetTuple3(i, s.u[i], s.v[i], s.w[i]);
    grid->GetPointData()->AddArray(velocity);
    addArray<vtkIntArray>(grid, "type", s.type);
    addArray<vtkDoubleArray>(grid, "n", s.n);
    addArray<vtkIntArray>(grid, "surface", s.surface);
    addArray<vtkIntArray>(grid, "id", s.id);
    grid->GetPointData()->SetActiveScalars("p");
    grid->GetPointData()->SetActiveVectors("U");

    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(grid);
    if (binary) {
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToZLib();
    } else {
        writer->SetDataModeToAscii();
    }
    if (writer->Write() != 1) throw std::runtime_error("VTK could not write '" + path.string() + "'");
}

}  // namespace mps
