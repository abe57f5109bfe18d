#include "runs/track_vtk_series.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace vti::runs {

namespace {

enum Part : int { rail = 0, sleeper = 1, fastening = 2, contact = 3 };

// Global vector of a node's (x', y', z) components, its frame turned by its heading.
Eigen::Vector3d to_global(const fe::Node& n, double ux, double uy, double uz) {
  const double c = std::cos(n.heading_rad), s = std::sin(n.heading_rad);
  return {c * ux - s * uy, s * ux + c * uy, uz};
}

double dof_value(int dof, const fe::TrackSolver& solver, bool velocity) {
  if (dof == fe::kNoDof) return 0.0;
  return velocity ? solver.velocity(dof) : solver.displacement(dof);
}

Eigen::Vector3d node_vector(const fe::Node& n, const fe::TrackSolver& solver, bool velocity) {
  return to_global(n, dof_value(n.dof_of(fe::DofKind::ux), solver, velocity),
                   dof_value(n.dof_of(fe::DofKind::uy), solver, velocity),
                   dof_value(n.dof_of(fe::DofKind::uz), solver, velocity));
}

// The point on rail `rail` at arc length s, between its nodes (linear in s).
Eigen::Vector3d rail_point(const fe::TrackModel& m, int rail, double s) {
  const fe::Rail& r = m.rails.at(static_cast<std::size_t>(rail));
  const auto hi = std::upper_bound(r.s_m.begin(), r.s_m.end(), s);
  const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(hi - r.s_m.begin()), 1,
                                                r.s_m.size() - 1);
  const double w = std::clamp((s - r.s_m[j - 1]) / (r.s_m[j] - r.s_m[j - 1]), 0.0, 1.0);
  const auto& a = m.nodes.at(static_cast<std::size_t>(r.nodes[j - 1])).xyz_m;
  const auto& b = m.nodes.at(static_cast<std::size_t>(r.nodes[j])).xyz_m;
  return a + w * (b - a);
}

void write_array(std::ofstream& f, const char* type, const std::string& name, int components,
                 const std::vector<double>& values) {
  f << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
    << components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < values.size(); ++i)
    f << fmt::format("{:.9g}", values[i]) << ((i + 1) % static_cast<std::size_t>(components) ? " " : "\n");
  f << "</DataArray>\n";
}

template <typename Int>
void write_ints(std::ofstream& f, const char* type, const std::string& name,
                const std::vector<Int>& values) {
  f << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < values.size(); ++i) f << values[i] << ((i + 1) % 12 ? " " : "\n");
  f << "\n</DataArray>\n";
}

}  // namespace

TrackVtkSeries::TrackVtkSeries(const fe::TrackModel& model, std::filesystem::path out_dir,
                               double interval_s, Start start)
    : model_(model), out_dir_(std::move(out_dir)), interval_s_(interval_s) {
  if (!(interval_s_ > 0)) throw std::invalid_argument("TrackVtkSeries: interval_s must be > 0");
  if (start == Start::fresh) {
    std::error_code ec;
    std::filesystem::remove_all(out_dir_ / "track", ec);
    std::filesystem::remove(out_dir_ / "track.pvd", ec);
  }
  std::filesystem::create_directories(out_dir_ / "track");

  std::vector<int> node_of_dof(static_cast<std::size_t>(model.dof_count), -1);
  for (const fe::Node& n : model.nodes)
    for (int d : n.dof)
      if (d != fe::kNoDof) node_of_dof[static_cast<std::size_t>(d)] = n.id;
  std::vector<bool> on_rail(model.nodes.size(), false);
  for (const fe::Rail& r : model.rails)
    for (int n : r.nodes) on_rail[static_cast<std::size_t>(n)] = true;
  std::set<std::pair<int, int>> edges;
  for (int col = 0; col < model.K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(model.K, col); it; ++it) {
      const int a = node_of_dof[static_cast<std::size_t>(it.row())];
      const int b = node_of_dof[static_cast<std::size_t>(it.col())];
      if (a >= 0 && b >= 0 && a < b && it.value() != 0.0) edges.insert({a, b});
    }
  for (const auto& [a, b] : edges) {
    lines_.push_back({a, b});
    const bool ra = on_rail[static_cast<std::size_t>(a)], rb = on_rail[static_cast<std::size_t>(b)];
    line_part_.push_back(ra && rb ? Part::rail : (!ra && !rb ? Part::sleeper : Part::fastening));
  }
}

void TrackVtkSeries::write_if_due(const fe::TrackSolver& solver,
                                  std::span<const fe::RailLoad> loads) {
  if (solver.time_s() >= next_t_ - 1e-9 * interval_s_) {
    write(solver, loads);
    while (next_t_ <= solver.time_s() + 1e-9 * interval_s_) next_t_ += interval_s_;
  }
}

void TrackVtkSeries::finish(const fe::TrackSolver& solver, std::span<const fe::RailLoad> loads) {
  if (steps_.empty() || steps_.back().first < solver.time_s() - 1e-12) write(solver, loads);
  const auto pvd = out_dir_ / "track.pvd";
  const auto partial = out_dir_ / "track.pvd.partial";
  {
    std::ofstream f(partial);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& [t, file] : steps_)
      f << fmt::format("<DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                       file);
    f << "</Collection>\n</VTKFile>\n";
    f.close();
    if (f.fail()) throw std::runtime_error("cannot write '" + partial.string() + "'");
  }
  std::filesystem::rename(partial, pvd);
}

std::string TrackVtkSeries::file_name(std::size_t index) {
  return fmt::format("track/step_{:06d}.vtu", index);
}

void TrackVtkSeries::write_state(state_io::StateWriter& out) const {
  out.put("vtk.next_t_s", next_t_);
  std::vector<double> times;
  for (const auto& step : steps_) times.push_back(step.first);
  out.put("vtk.file_times_s", times);
}

void TrackVtkSeries::read_state(state_io::StateReader& in) {
  in.get("vtk.next_t_s", next_t_);
  std::vector<double> times;
  in.get("vtk.file_times_s", times);
  steps_.clear();
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::string name = file_name(i);
    if (!std::filesystem::is_regular_file(out_dir_ / name))
      in.fail("vtk.file_times_s", "the ParaView series of the checkpoint has " +
                                      std::to_string(times.size()) + " files, " +
                                      (out_dir_ / name).string() + " is missing");
    steps_.push_back({times[i], name});
  }
  // What the interrupted run wrote after the checkpoint: the resumed run writes it again.
  std::error_code ec;
  std::filesystem::remove(out_dir_ / "track.pvd", ec);
  for (std::size_t i = times.size(); std::filesystem::exists(out_dir_ / file_name(i)); ++i)
    std::filesystem::remove(out_dir_ / file_name(i), ec);
}

void TrackVtkSeries::write(const fe::TrackSolver& solver, std::span<const fe::RailLoad> loads) {
  const std::size_t nodes = model_.nodes.size(), points = nodes + loads.size();
  std::vector<double> xyz, u, v, f;
  xyz.reserve(3 * points);
  u.reserve(3 * points);
  v.reserve(3 * points);
  f.assign(3 * points, 0.0);
  auto push = [](std::vector<double>& a, const Eigen::Vector3d& x) {
    a.insert(a.end(), {x.x(), x.y(), x.z()});
  };
  for (const fe::Node& n : model_.nodes) {
    push(xyz, n.xyz_m);
    push(u, node_vector(n, solver, false));
    push(v, node_vector(n, solver, true));
  }
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const fe::RailLoad& l = loads[i];
    push(xyz, rail_point(model_, l.rail, l.s_m));
    const fe::RailSectionState st = solver.sample(l.rail, l.s_m);
    // The section state is in the rail's frame at s: take the heading of its nearest node.
    const fe::Rail& r = model_.rails.at(static_cast<std::size_t>(l.rail));
    const auto k = static_cast<std::size_t>(
        std::lower_bound(r.s_m.begin(), r.s_m.end(), l.s_m) - r.s_m.begin());
    const fe::Node& near = model_.nodes.at(static_cast<std::size_t>(r.nodes[std::min(k, r.nodes.size() - 1)]));
    push(u, to_global(near, 0.0, st.uy_m, st.uz_m));
    push(v, to_global(near, 0.0, st.vy_mps, st.vz_mps));
    const Eigen::Vector3d force = to_global(near, l.Fx_N, l.Fy_N, l.Fz_N);
    for (int c = 0; c < 3; ++c) f[3 * (nodes + i) + static_cast<std::size_t>(c)] = force[c];
  }
  std::vector<long> connectivity, offsets;
  std::vector<int> types, parts;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    connectivity.insert(connectivity.end(), {lines_[i].first, lines_[i].second});
    offsets.push_back(static_cast<long>(connectivity.size()));
    types.push_back(3);  // VTK_LINE
    parts.push_back(line_part_[i]);
  }
  for (std::size_t i = 0; i < loads.size(); ++i) {
    connectivity.push_back(static_cast<long>(nodes + i));
    offsets.push_back(static_cast<long>(connectivity.size()));
    types.push_back(1);  // VTK_VERTEX
    parts.push_back(Part::contact);
  }
  const std::string name = file_name(steps_.size());
  std::ofstream file(out_dir_ / name);
  file << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
       << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points, types.size())
       << "<PointData Vectors=\"displacement_m\">\n";
  write_array(file, "Float64", "displacement_m", 3, u);
  write_array(file, "Float64", "velocity_m_per_s", 3, v);
  write_array(file, "Float64", "contact_force_N", 3, f);
  file << "</PointData>\n<CellData Scalars=\"part\">\n";
  write_ints(file, "Int32", "part", parts);
  file << "</CellData>\n<Points>\n";
  write_array(file, "Float64", "Points", 3, xyz);
  file << "</Points>\n<Cells>\n";
  write_ints(file, "Int64", "connectivity", connectivity);
  write_ints(file, "Int64", "offsets", offsets);
  write_ints(file, "UInt8", "types", types);
  file << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  file.close();
  if (file.fail()) throw std::runtime_error("cannot write '" + (out_dir_ / name).string() + "'");
  steps_.push_back({solver.time_s(), name});
}

}  // namespace vti::runs
