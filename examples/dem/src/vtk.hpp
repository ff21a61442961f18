// Reference DEM: VTK XML PolyData files (.vtp, binary data appended raw) and their ParaView time
// series (.pvd). No dependency: the format is small (VTK's "VTK File Formats", XML section).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dem::vtk {

/// One data array of a piece: `components` values per point or cell, Float64 or Int32.
struct Array {
  std::string name;
  int components = 1;
  std::vector<double> float64;       ///< used when int32 is empty
  std::vector<std::int32_t> int32;
};

/// A PolyData piece: points, and cells that are vertices (one point each) or lines (two).
struct PolyData {
  std::vector<double> points;        ///< x, y, z per point [m]
  std::vector<std::int64_t> verts;   ///< point index per vertex cell
  std::vector<std::int64_t> lines;   ///< point pairs per line cell
  std::vector<Array> point_data, cell_data;
  double time = 0;                   ///< FieldData TimeValue [s]
  std::int64_t step = 0;             ///< FieldData Step
};

/// The .vtp file's bytes: XML header, then every array appended raw (UInt64 byte count + data).
std::string polydata_file(const PolyData& p);

/// Adds (or replaces) the frame of `step` in the time series `pvd_path`, dropping the frames of
/// later steps (a run resumed from a checkpoint rewrites them); `file` relative to the .pvd.
void update_time_series(const std::string& pvd_path, const std::string& file, std::int64_t step, double time);

}  // namespace dem::vtk
