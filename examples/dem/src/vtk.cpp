// Reference DEM: VTK XML PolyData writer and .pvd time series (vtk.hpp).
#include "vtk.hpp"

#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "dem.hpp"

namespace dem::vtk {
namespace {

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// The appended section: blocks of (UInt64 byte count, data); each DataArray names its offset.
class Appended {
 public:
  template <class T>
  std::size_t add(const std::vector<T>& values) {
    const std::size_t offset = bytes_.size();
    const std::uint64_t count = values.size() * sizeof(T);
    bytes_.append(reinterpret_cast<const char*>(&count), sizeof count);
    if (count > 0) bytes_.append(reinterpret_cast<const char*>(values.data()), count);
    return offset;
  }
  const std::string& bytes() const noexcept { return bytes_; }

 private:
  std::string bytes_;
};

void data_array(std::ostream& o, Appended& a, const Array& array) {
  const bool ints = !array.int32.empty();
  const std::size_t offset = ints ? a.add(array.int32) : a.add(array.float64);
  o << "        <DataArray type=\"" << (ints ? "Int32" : "Float64") << "\" Name=\"" << array.name
    << "\" NumberOfComponents=\"" << array.components << "\" format=\"appended\" offset=\"" << offset
    << "\"/>\n";
}

void cells(std::ostream& o, Appended& a, const char* tag, const std::vector<std::int64_t>& connectivity,
           std::int64_t per_cell) {
  std::vector<std::int64_t> offsets(connectivity.size() / std::size_t(per_cell));
  for (std::size_t k = 0; k < offsets.size(); ++k) offsets[k] = std::int64_t(k + 1) * per_cell;
  o << "      <" << tag << ">\n";
  o << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" << a.add(connectivity)
    << "\"/>\n";
  o << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" << a.add(offsets) << "\"/>\n";
  o << "      </" << tag << ">\n";
}

}  // namespace

std::string polydata_file(const PolyData& p) {
  Appended a;
  std::ostringstream o;
  o.precision(std::numeric_limits<double>::max_digits10);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
    << (little_endian() ? "LittleEndian" : "BigEndian") << "\" header_type=\"UInt64\">\n  <PolyData>\n";
  o << "    <FieldData>\n";
  o << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"appended\" offset=\""
    << a.add(std::vector<double>{p.time}) << "\"/>\n";
  o << "      <DataArray type=\"Int64\" Name=\"Step\" NumberOfTuples=\"1\" format=\"appended\" offset=\""
    << a.add(std::vector<std::int64_t>{p.step}) << "\"/>\n";
  o << "    </FieldData>\n";
  o << "    <Piece NumberOfPoints=\"" << p.points.size() / 3 << "\" NumberOfVerts=\"" << p.verts.size()
    << "\" NumberOfLines=\"" << p.lines.size() / 2 << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  for (const auto& [tag, arrays] : {std::pair{"PointData", &p.point_data}, std::pair{"CellData", &p.cell_data}}) {
    o << "      <" << tag << ">\n";
    for (const Array& array : *arrays) data_array(o, a, array);
    o << "      </" << tag << ">\n";
  }
  o << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\""
    << a.add(p.points) << "\"/>\n      </Points>\n";
  cells(o, a, "Verts", p.verts, 1);
  cells(o, a, "Lines", p.lines, 2);
  o << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  return o.str() + a.bytes() + "\n  </AppendedData>\n</VTKFile>\n";
}

void update_time_series(const std::string& pvd_path, const std::string& file, std::int64_t step, double time) {
  // This writer's own lines: <DataSet timestep="T" step="N" part="0" file="F"/>, one per frame.
  std::map<std::int64_t, std::string> frames;
  std::ifstream in(pvd_path);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(" step=\"");
    if (line.find("<DataSet ") == std::string::npos || at == std::string::npos) continue;
    const std::int64_t s = std::stoll(line.substr(at + 7));
    if (s < step) frames[s] = line;
  }
  std::ostringstream entry;
  entry.precision(std::numeric_limits<double>::max_digits10);
  entry << "    <DataSet timestep=\"" << time << "\" step=\"" << step << "\" part=\"0\" file=\"" << file << "\"/>";
  frames[step] = entry.str();
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const auto& [s, line] : frames) out += line + "\n";
  out += "  </Collection>\n</VTKFile>\n";
  write_atomically(pvd_path, out);
}

}  // namespace dem::vtk
