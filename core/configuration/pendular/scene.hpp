#pragma once
// Builds a Simulation from a scene file: every section is parsed against its
// parameter table (unknown keys, wrong types and out-of-range values are refused
// with the file, line and path), plugins are created by name through the registry,
// and only what the scene names is constructed.
//
//   plugins:    [lib.so, ...]                       optional
//   particles:  {data_file: packing.data}           LAMMPS/LIGGGHTS data file (relative to the YAML)
//           or  {generate: {count, diameter_min, diameter_max, solid_fraction, initial_scale, seed}}
//   material:   {density, youngs_modulus, poisson_ratio, restitution, friction}   Table 1 defaults
//   contact:    {model: hertz-mindlin, ...}
//   bridge:     {model: none | toroidal | young-laplace | tabulated, ...}          default none
//   capillary:  {suction, surface_tension, contact_angle}                         required when wet
//   integrator: {model: velocity-verlet}
//   walls:      {enabled: true}                     the data file's box, six smooth planes
//   time_step:  {value: 0 s, rayleigh_fraction: 0.2}
//   neighbor:   {skin: 0 m, resort_interval: 1000}  skin 0: 0.1 x the mean diameter
//   threads:    0                                   engine threads, 0: OMP_NUM_THREADS or the CPUs
#include <memory>
#include <string>
#include <vector>

#include "pendular/scene_file.hpp"
#include "pendular/simulation.hpp"

namespace pendular {

struct BuiltScene {
  std::unique_ptr<Simulation> simulation;
  double rayleigh_time_step = 0.0;
  std::string contact_model, bridge_model, integrator_model;
  // Every section with its defaults filled in, for config.resolved.yaml.
  YAML::Node resolved;
};

// A scene section that is a parameter table of its own (not a plugin), for
// `pendular plugins`: "material", "time_step", "particles.generate", ...
struct SectionTable {
  std::string section, summary;
  std::vector<ParameterSpec> parameters;
};
std::vector<SectionTable> scene_section_tables();

// The top-level sections build_scene() understands (others may add theirs).
std::vector<std::string> engine_sections();

// `extra_sections`: further top-level keys the caller handles itself (stages, output).
BuiltScene build_scene(const SceneFile& file, const std::vector<std::string>& extra_sections = {});

}  // namespace pendular
