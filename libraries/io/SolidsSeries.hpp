#pragma once
// The time series of one rigid body, postProcessing/solids/<startTime>/<body>.dat
// (DESIGN.md, Case directory): written by gcsphSolve one row per write
// (SolidsSeriesWriter.hpp), read back by gcsphDrag and plot scripts
// (SolidsSeriesReader.hpp). Plain numbers only: io sits below solids, so the solver turns
// its solids::RigidBody / BodyLoads into these.
//
// The file (here with shortened rows):
//   # gcsph solids series 1: one rigid body, SI units, world frame, moments about the centre of mass
//   # body sphere
//   # density 1250
//   # volume 8.181230868723419e-09
//   # mass 1.0226538585904274e-05
//   # projectedArea 4.908738521234052e-06
//   # characteristicLength 0.0025
//   # rhoFluid 1000
//   # nu 1e-06
//   # gravity 0 -9.81 0
//   # time x y z qw qx qy qz Ux Uy Uz omegax omegay omegaz Fpx Fpy Fpz Fvx Fvy Fvz Fcx Fcy Fcz Mpx ... Mcz
//   0 0.0075 0.04 0.00125 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
//   0.01 0.0075 0.0399873 0.00125 1 0 0 0 0 -0.0025 0 ...
// Header keys: the body's name; rho_s (kg/m^3); V_s (m^3, exact, from the geometry); m_s
// (kg); A_p (m^2), the body's shadow along gravity (0 without gravity); l_c (m), the length
// of Re; rho_f (kg/m^3); nu (m^2/s); g (m/s^2). Columns: time; position of the centre of
// mass; orientation quaternion, body to world (w x y z); velocity; angular velocity;
// pressure, viscous and contact force (the hydrodynamic force (31) split into its -p n and
// viscous-traction parts; contact from the DEM part); the same three moments (32). Weight
// and buoyancy (28) are not columns: they follow from the header, (m_s - rho_f V_s) g.
//
// Numbers are written in the shortest text that reads back to the same double
// (io::formatNumber, std::to_chars): a row read back is bit-identical to the row written,
// about 17 significant digits where a number needs them and fewer where it does not.
#include "core/FieldIO.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::io {

// The constants of one body and of the fluid around it (the '#' lines of the header).
struct SolidsSeriesHeader {
  std::string body;                 // the body's name in constant/solidsDict
  double density = 0;               // rho_s
  double volume = 0;                // V_s
  double mass = 0;                  // m_s
  double projectedArea = 0;         // A_p along gravity; 0 when there is no gravity
  double characteristicLength = 0;  // l_c of Re
  double fluidDensity = 0;          // rho_f (key rhoFluid)
  double nu = 0;                    // kinematic viscosity
  core::Vector gravity = {0, 0, 0}; // g
};

// One row: the state and the loads at one time.
struct SolidsSeriesRow {
  double time = 0;
  core::Vector position = {0, 0, 0};
  std::array<double, 4> orientation = {1, 0, 0, 0}; // w x y z
  core::Vector velocity = {0, 0, 0};
  core::Vector angularVelocity = {0, 0, 0};
  core::Vector pressureForce = {0, 0, 0};
  core::Vector viscousForce = {0, 0, 0};
  core::Vector contactForce = {0, 0, 0};
  core::Vector pressureMoment = {0, 0, 0};
  core::Vector viscousMoment = {0, 0, 0};
  core::Vector contactMoment = {0, 0, 0};
};

// A series as read: one file, or the files of several runs merged (readMergedSolidsSeries).
struct SolidsSeries {
  SolidsSeriesHeader header;
  std::vector<SolidsSeriesRow> rows; // strictly increasing times
  std::vector<std::string> files;    // where the rows came from, in time order
  std::vector<std::string> notes;    // what the reader left out and why (an interrupted last row)
};

// The first line of every series file, and the format's version in it.
inline constexpr std::string_view solidsSeriesTitle =
    "gcsph solids series 1: one rigid body, SI units, world frame, moments about the centre of mass";

// The 32 column names, in file order.
inline constexpr std::array<std::string_view, 32> solidsSeriesColumns = {
    "time",   "x",      "y",      "z",   "qw",  "qx",  "qy",  "qz",  "Ux",  "Uy",  "Uz",
    "omegax", "omegay", "omegaz", "Fpx", "Fpy", "Fpz", "Fvx", "Fvy", "Fvz", "Fcx", "Fcy",
    "Fcz",    "Mpx",    "Mpy",    "Mpz", "Mvx", "Mvy", "Mvz", "Mcx", "Mcy", "Mcz"};

// The row as 32 numbers in column order, and back.
std::array<double, 32> rowValues(const SolidsSeriesRow& row);
SolidsSeriesRow rowFromValues(const std::array<double, 32>& values);

// The header's numeric constants by key, in file order (body is separate):
// density volume mass projectedArea characteristicLength rhoFluid nu gravity.
inline constexpr std::array<std::string_view, 8> solidsSeriesHeaderKeys = {
    "density", "volume", "mass", "projectedArea", "characteristicLength", "rhoFluid", "nu", "gravity"};

} // namespace gcsph::io
