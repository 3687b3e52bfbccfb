#include "shard/output/vtu_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "shard/output/atomic_file.hpp"
#include "shard/particles/field_registry.hpp"

namespace shard::output {

namespace {

// One point array of an output quantity of the registry, n particles.
vtkSmartPointer<vtkDataArray> point_array(const OutputField& f, const OutputContext& ctx,
                                          std::size_t n) {
  vtkSmartPointer<vtkDataArray> a;
  if (f.type == OutputType::int32)
    a = vtkSmartPointer<vtkIntArray>::New();
  else
    a = vtkSmartPointer<vtkDoubleArray>::New();
  const std::string name(f.name);
  a->SetName(name.c_str());
  a->SetNumberOfComponents(f.components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  if (!f.component_names.empty()) {
    std::string_view rest = f.component_names;
    for (int c = 0; c < f.components; ++c) {
      const auto comma = rest.find(',');
      const std::string comp(rest.substr(0, comma));
      a->SetComponentName(c, comp.c_str());
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
  }
  double v[8];
  for (std::size_t i = 0; i < n; ++i) {
    f.fill(ctx, i, v);
    a->SetTuple(static_cast<vtkIdType>(i), v);
  }
  return a;
}

vtkNew<vtkStringArray> string_array(const char* name, const std::vector<std::string>& items) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(items.size()));
  for (std::size_t k = 0; k < items.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), items[k]);
  return a;
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const ParticleStore& s, const VtuFrame& frame) {
  std::vector<std::string> fields = frame.fields.empty() ? default_output_fields() : frame.fields;
  for (const auto& f : fields)
    if (!find_output_field(f)) throw std::invalid_argument("unknown output field \"" + f + "\"");
  if (std::find(fields.begin(), fields.end(), "id") == fields.end()) fields.emplace_back("id");
  const std::size_t n = std::min(s.n_owned, s.size());
  const auto N = static_cast<vtkIdType>(n);

  vtkNew<vtkUnstructuredGrid> grid;

  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(N);
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {s.x[i], s.y[i], 0.0};
    coords->SetTypedTuple(static_cast<vtkIdType>(i), p);
  }
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  grid->SetPoints(points);

  // One VTK_VERTEX per particle: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(N + 1);
  conn->SetNumberOfTuples(N);
  for (vtkIdType i = 0; i < N; ++i) {
    offsets->SetValue(i, i);
    conn->SetValue(i, i);
  }
  offsets->SetValue(N, N);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfTuples(N);
  types->FillValue(VTK_VERTEX);
  grid->SetCells(types, cells);

  const OutputContext ctx{s, frame.body_material};
  std::vector<std::string> units;
  for (const auto& name : fields) {
    const OutputField& f = *find_output_field(name);
    grid->GetPointData()->AddArray(point_array(f, ctx, n));
    units.push_back(name + "=" + std::string(output_unit(f, frame.geometry)));
  }

  vtkNew<vtkDoubleArray> time;
  time->SetName("TIME");
  time->SetNumberOfTuples(1);
  time->SetValue(0, frame.time);
  vtkNew<vtkTypeInt64Array> step;
  step->SetName("STEP");
  step->SetNumberOfTuples(1);
  step->SetValue(0, frame.step);
  vtkFieldData* fd = grid->GetFieldData();
  fd->AddArray(time);
  fd->AddArray(step);
  fd->AddArray(string_array("FIELD_UNITS", units));
  fd->AddArray(string_array("BODY_NAMES", frame.body_names));
  fd->AddArray(string_array("MATERIAL_NAMES", frame.material_names));

  AtomicFile out(path);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->SetFileName(out.temp_path().c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(1);  // the fastest: particle doubles compress little at any level
  w->SetHeaderTypeToUInt64();
  w->SetIdTypeToInt64();
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw IoError("cannot write " + path.string() + " (VTK error code " +
                  std::to_string(w->GetErrorCode()) + ")");
  out.commit();
}

}  // namespace shard::output
