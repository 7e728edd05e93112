#include "wallbench/vtk_series.hpp"

#include <cstdio>
#include <iomanip>
#include <sstream>

#include "wallbench/atomic_file.hpp"

namespace wallbench {
namespace fs = std::filesystem;

VtkSeries::VtkSeries(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_ / "vtk"); }

namespace {
template <class Get>
void data_array(std::ostream& out, const char* name, const char* type, int components, std::size_t n, Get get) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
      << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << get(i) << '\n';
  out << "        </DataArray>\n";
}

void write_vtu(const fs::path& file, double time, std::size_t n, const double* x, const double* y, const double* vx, const double* vy,
               const double* rho, const double* p, const std::int64_t* id, int type) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << time << "</DataArray>\n    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n      <PointData>\n";
  data_array(out, "velocity", "Float64", 3, n, [&](std::size_t i) {
    std::ostringstream s;
    s << std::setprecision(9) << vx[i] << ' ' << vy[i] << " 0";
    return s.str();
  });
  data_array(out, "density", "Float64", 1, n, [&](std::size_t i) { return rho[i]; });
  data_array(out, "pressure", "Float64", 1, n, [&](std::size_t i) { return p[i]; });
  data_array(out, "id", "Int64", 1, n, [&](std::size_t i) { return id ? id[i] : static_cast<std::int64_t>(i); });
  data_array(out, "type", "Int32", 1, n, [&](std::size_t) { return type; });
  out << "      </PointData>\n      <Points>\n";
  data_array(out, "Points", "Float64", 3, n, [&](std::size_t i) {
    std::ostringstream s;
    s << std::setprecision(12) << x[i] << ' ' << y[i] << " 0";
    return s.str();
  });
  out << "      </Points>\n      <Cells>\n";
  data_array(out, "connectivity", "Int64", 1, n, [&](std::size_t i) { return i; });
  data_array(out, "offsets", "Int64", 1, n, [&](std::size_t i) { return i + 1; });
  data_array(out, "types", "UInt8", 1, n, [&](std::size_t) { return 1; });  // VTK_VERTEX
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(file, out.str());
}
}  // namespace

void VtkSeries::write_frame(double time, const FluidParticles& f, const WallParticles& w) {
  char name[64];
  std::snprintf(name, sizeof name, "vtk/fluid_%05d.vtu", frames_);
  write_vtu(dir_ / name, time, f.size(), f.x.data(), f.y.data(), f.vx.data(), f.vy.data(), f.rho.data(), f.p.data(), f.id.data(), 0);
  entries_.emplace_back(time, std::string("0:") + name);
  std::snprintf(name, sizeof name, "vtk/wall_%05d.vtu", frames_);
  write_vtu(dir_ / name, time, w.size(), w.x.data(), w.y.data(), w.vx.data(), w.vy.data(), w.rho.data(), w.p.data(), nullptr, 1);
  entries_.emplace_back(time, std::string("1:") + name);
  ++frames_;
  write_pvd();
}

nlohmann::json VtkSeries::state() const {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& [t, entry] : entries_) entries.push_back({t, entry});
  return {{"frames", frames_}, {"entries", entries}};
}

void VtkSeries::restore(const nlohmann::json& j) {
  frames_ = j.at("frames");
  entries_.clear();
  for (const auto& e : j.at("entries")) entries_.emplace_back(e.at(0).get<double>(), e.at(1).get<std::string>());
  for (const auto& file : fs::directory_iterator(dir_ / "vtk")) {
    int index = -1;
    char part[8];
    if (std::sscanf(file.path().filename().c_str(), "%7[a-z]_%d.vtu", part, &index) == 2 && index >= frames_) fs::remove(file.path());
  }
  write_pvd();
}

void VtkSeries::write_pvd() const {
  std::ostringstream out;
  out << std::setprecision(10)
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& [t, entry] : entries_)
    out << "    <DataSet timestep=\"" << t << "\" part=\"" << entry.substr(0, 1) << "\" file=\"" << entry.substr(2) << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / "particles.pvd", out.str());
}

}  // namespace wallbench
