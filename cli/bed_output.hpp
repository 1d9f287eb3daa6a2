#pragma once
// Files of `wetparticles bed`: snapshots (CSV + PNG through the project's plot script) and
// ParaView-readable VTK legacy files of the particles and the gas.
#include <filesystem>
#include <string>

#include "bed/bed_run.hpp"

namespace wp::cli {

// <dir>/particles_<tag>.vtk: POLYDATA points with radius and velocity;
// <dir>/gas_<tag>.vtk: RECTILINEAR_GRID with cell data voidage, pressure, cell-centre velocity.
void write_bed_vtk(const bed::BedRun& run, const std::filesystem::path& dir, const std::string& tag);

// <dir>/snapshot_<tag>.csv (x, y, r) and <dir>/snapshot_<tag>.png (particle positions as points).
void write_bed_snapshot(const bed::BedRun& run, const std::filesystem::path& dir, const std::string& tag);

}  // namespace wp::cli
