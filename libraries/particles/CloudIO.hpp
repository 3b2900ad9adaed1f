#pragma once
// A particle cloud in a time folder, OpenFOAM's Lagrangian layout (DESIGN.md, Case
// directory): <timeDir>/lagrangian/<cloud>/<field>, one file per field, written and read
// through core/FieldIO.hpp (FoamFile header; ascii or binary list).
//
//   file       field of ParticleStore   FieldIO class   in layout
//   positions  position                 vectorField     fluid, boundary
//   U          velocity                 vectorField     fluid, boundary
//   p          p                        scalarField     fluid, boundary
//   rho        rho                      scalarField     fluid, boundary
//   mass       mass                     scalarField     fluid, boundary
//   kind       kind (0..3)              labelField      fluid, boundary
//   n          normal                   vectorField     boundary
//   dS         area                     scalarField     boundary
//   bodyId     bodyId                   labelField      boundary
//   bodyPosition bodyPosition           vectorField     boundary, with solidSurface particles
//   bodyNormal   bodyNormal             vectorField     boundary, with solidSurface particles
//
// The body-frame files (solids/RigidBody.hpp) belong to a boundary cloud that holds
// solidSurface particles: they are written only then (so a fluid-only case's files are
// what they were before solids existed), read when present (the store then has a body
// frame, ParticleStore::setBodyFrame), and required when a solidSurface particle exists.
//
// Files hold double (OpenFOAM's scalar) whatever Real is: a float store is widened on
// write, and a double file read into a float store is narrowed.
#include "core/FieldIO.hpp"
#include "parallel/Backend.hpp"
#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::particles {

// Which fields a cloud has on disk. Fluid clouds carry no boundary data: reading one
// sets normal = 0, area = 0 and bodyId = -1.
enum class CloudLayout { fluid, boundary };

// The field file names of a layout, in the order of the table above (without the
// body-frame files, which only some boundary clouds have).
std::vector<std::string> cloudFieldNames(CloudLayout layout);
// The body-frame files of a boundary cloud with solidSurface particles.
std::vector<std::string> bodyFrameFieldNames();

// The folder of a cloud: <timeDir>/lagrangian/<cloud>.
std::filesystem::path cloudPath(const std::filesystem::path& timeDir, std::string_view cloud);

// Writes the fields of `layout` from `store` (any memory space; copied to the host) into
// <timeDir>/lagrangian/<cloud>/, creating the folders. The headers' `location` is
// "<timeName>/lagrangian/<cloud>"; timeName defaults to timeDir's last component (pass
// the real time name when timeDir is a temporary folder that is renamed afterwards).
// A boundary cloud with solidSurface particles also gets bodyPosition and bodyNormal;
// core::Error if the store then has no body frame.
template <class Real>
void writeCloud(const std::filesystem::path& timeDir, std::string_view cloud, const ParticleStore<Real>& store,
                CloudLayout layout, core::WriteFormat format, std::string_view timeName = {});

// Reads <timeDir>/lagrangian/<cloud>/ into a store in memory space `space`. Throws a
// core::Error naming the file when a field file of `layout` is missing, and a
// core::FatalIOError naming it when a field's length differs from that of `positions`,
// a kind is not 0..3, a bodyId is below -1, or (float stores) a value overflows float.
// A boundary cloud's bodyPosition and bodyNormal are read when present (both or
// neither; the store then has a body frame); a solidSurface particle without them is a
// core::FatalIOError naming the kind file and the particle.
template <class Real>
ParticleStore<Real> readCloud(const std::filesystem::path& timeDir, std::string_view cloud, CloudLayout layout,
                              parallel::Backend space = parallel::Backend::cpu);

// The particles of a time folder in one host store, the fluid cloud first and then the
// boundary cloud (the order the solver keeps and writes back). A fluid-cloud particle of
// another kind, or a boundary-cloud particle of kind fluid, is an error naming the file.
// The store has a body frame when the boundary cloud has one (fluid particles get 0).
template <class Real>
ParticleStore<Real> readFluidAndBoundary(const std::filesystem::path& timeDir);

extern template void writeCloud<float>(const std::filesystem::path&, std::string_view, const ParticleStore<float>&,
                                       CloudLayout, core::WriteFormat, std::string_view);
extern template void writeCloud<double>(const std::filesystem::path&, std::string_view, const ParticleStore<double>&,
                                        CloudLayout, core::WriteFormat, std::string_view);
extern template ParticleStore<float> readCloud<float>(const std::filesystem::path&, std::string_view, CloudLayout,
                                                      parallel::Backend);
extern template ParticleStore<double> readCloud<double>(const std::filesystem::path&, std::string_view, CloudLayout,
                                                        parallel::Backend);

extern template ParticleStore<float> readFluidAndBoundary<float>(const std::filesystem::path&);
extern template ParticleStore<double> readFluidAndBoundary<double>(const std::filesystem::path&);

}  // namespace gcsph::particles
