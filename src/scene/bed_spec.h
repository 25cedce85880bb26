// BedSpec: the granular bed a scene asks for (materials, pair table, soil bin, how it is
// filled and settled, where the settled bed is kept), as plain SI structs.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/vec.h"

namespace tilth::scene {

struct MaterialSpec {
  std::string name;
  SourceLocation where;
  double density = 0.0;        // kg/m^3
  double shear_modulus = 0.0;  // Pa
  double poisson = 0.0;        // 1
};

// Interaction of two materials, written "a-b" in the scene.
struct PairSpec {
  std::string a, b;
  SourceLocation where;
  double restitution = 0.5;       // 1
  double friction = 0.5;          // 1
  double rolling_friction = 0.0;  // 1
};

// Spheres on a jittered lattice in the bin, settled under gravity, then (optionally) the
// particle density scaled so the bulk density measured in cubes hits the target (SPEC M1).
struct FillSpec {
  std::string material;
  SourceLocation material_where;
  double radius = 0.01;                       // m
  double radius_spread = 0.0;                 // 1, radii uniform in r (1 +/- spread)
  double height = 0.0;                        // m above the bin floor the lattice reaches
  std::optional<std::array<Vec3, 2>> region;  // m, lattice box inside the bin (default: the
                                              // bin's floor area up to `height`)
  double pitch_factor = 2.1;                  // 1, lattice pitch / r_max
  double jitter = 0.04;                       // 1, of the radius
  std::optional<double> bulk_density;         // kg/m^3, target
  double cube = 0.3;                          // m, edge of the measuring cubes
  double settle_energy = 1e-7;                // J per particle: settled below this
  double settle_time = 3.0;                   // s, longest settling allowed
  std::uint64_t seed = 1;
};

// bed.tube: a hollow tube of spheres (the straw of SPEC M3), rings of `per_ring` spheres
// on the mid-wall circle, `rings` rings evenly along the axis; made at the start, unsettled.
struct TubeSpec {
  std::string material;
  SourceLocation where, material_where;
  double radius = 0.0;          // m, sphere radius
  double length = 0.0;          // m, end to end (outer faces of the end rings' spheres)
  double outer_diameter = 0.0;  // m
  double wall = 0.0;            // m, wall thickness; the spheres sit on (D - wall) / 2
  int rings = 0, per_ring = 0;
  Vec3 axis = Vec3::UnitX();   // unit
  Vec3 centre = Vec3::Zero();  // m, the tube's middle
  double angle = 0.0;          // rad, of the first sphere of each ring from the lowest point
  // Copies side by side (SPEC M3's rotary rig cuts five straws): copy k centred at
  // centre + (k - (copies - 1) / 2) spacing.
  int copies = 1;
  Vec3 spacing = Vec3::Zero();  // m
  SourceLocation spacing_where;
};

// bed.bonds: bonded-particle model (SPEC M3 bond law, docs/bonds.md): which particles are
// bonded, within what gap, when, with what parameters.
struct BondsSpec {
  SourceLocation where;
  std::string material;  // particles of this material are bonded to each other
  SourceLocation material_where;
  std::string cross;  // particles of this material are bonded to those of `material` (M2 stubble)
  SourceLocation cross_where;
  double normal_stiffness = 0.0;  // N/m^3, k_n
  double shear_stiffness = 0.0;   // N/m^3, k_t
  double radius = 0.0;            // m, R_B
  double normal_strength = 0.0;   // Pa, sigma_max
  double shear_strength = 0.0;    // Pa, tau_max
  double damping = 0.0;           // 1, zeta
  double torsion_factor = 2.0;    // 1, c of the torsion term (SPEC: 2)
  double max_gap = -1.0;          // m, surface gap below which a pair is bonded (< 0: unset)
  double contact_radius = 0.0;    // m, EDEM contact radius: centres closer than 2x (0: unset)
  double at = 0.0;                // s, when the bonds form
};

// The liquid-transfer model of SPEC M1 (dem/liquid/liquid.h); defaults are the SPEC's values.
struct LiquidModelSpec {
  std::string material;  // the liquid's material; every other particle material is a solid
  SourceLocation where, material_where;
  double absorption_time = 1.0e-3;    // s
  double conduction_time = 29.89;     // s
  double min_gradient = 0.00666;      // 1, content difference below which nothing flows
  double initial_content = 0.0863;    // 1, liquid content of solids when the run starts
  double min_volume_fraction = 0.05;  // 1, droplet volume at which it is spent
  double saturation = 0.2860;         // 1
};

// bed.drag: still air's drag on the materials it names (SPEC M4: F = -(C_a S rho_air / 2)
// |v| v; dem/drag/air_drag.h); materials not named feel none.
struct AirDragSpec {
  SourceLocation where;
  double air_density = 1.205;  // kg/m^3, dry air at 20 deg C and 1 atm
  struct Coefficient {
    std::string material;
    SourceLocation where;
    double value = 0.0;  // -, C_a
  };
  std::vector<Coefficient> coefficients;  // bed.drag.materials.NAME.coefficient
};

// bed.sources.NAME: particles of a size distribution, or clumps of a template, made in a
// box at a rate (a stream).
struct SourceSpec {
  std::string name;
  SourceLocation where;
  std::string material;
  SourceLocation material_where;
  std::string templ;  // a bed.templates name: clumps instead of spheres ("" = spheres)
  SourceLocation templ_where;
  double radius = 0.0, radius_sd = 0.0;  // m, normal distribution truncated at 3 sd
  std::array<Vec3, 2> region{};          // m, lo and hi
  double rate = 0.0;                     // 1/s (or mass_rate)
  double mass_rate = 0.0;                // kg/s
  double start = 0.0;                    // s
  double duration = 1e300;               // s
  Vec3 velocity = Vec3::Zero();          // m/s
  std::uint64_t seed = 1;
  // place: centres: the region bounds clumps' centres of mass, not their spheres.
  bool centres_only = false;
  // A machine link the stream moves with: region and velocity are in its frame ("" = fixed).
  std::string link;
  SourceLocation link_where;
};

// bed.templates.NAME: a rigid clump of `spheres` equal spheres evenly along a line, end to
// end `length` (SPEC M1 and M2 straw, M4 stalk; dem/clumps/clump_template.h).
struct TemplateSpec {
  std::string name;
  SourceLocation where;
  std::string material;
  SourceLocation material_where;
  int spheres = 0;
  double radius = 0.0;  // m
  double length = 0.0;  // m
};

// bed.strew.NAME: clumps of a template laid at random on the settled bed (SPEC M1: straw at
// 0.3 kg/m^2), then settled with it.
struct StrewSpec {
  std::string name;
  SourceLocation where;
  std::string templ;
  SourceLocation templ_where;
  double mass_per_area = 0.0;                 // kg/m^2 of the region's floor area
  std::optional<std::array<Vec3, 2>> region;  // m, x-y area (z ignored); default the fill's
  std::string orientation = "lying";          // "upright" (stubble), "random" (uniform)
  std::uint64_t seed = 1;
};

// bed.clamps.NAME: the plain spheres whose centres lie in `region` (world, m) when the run
// starts, held rigidly by a machine link (or fixed in space), which carries their reaction
// (SPEC M3's rotary cutting rig: straw clamped at both ends; dem/clamps/clamp.h).
struct ClampSpec {
  std::string name;
  SourceLocation where;
  std::array<Vec3, 2> region{};  // m, lo and hi
  SourceLocation region_where;
  std::string link;  // "" = fixed in space
  SourceLocation link_where;
};

struct BedSpec {
  SourceLocation where;
  std::vector<MaterialSpec> materials;
  std::vector<PairSpec> pairs;
  std::string rolling = "constant_torque";  // or "edem", "none"
  std::optional<double> dt;                 // s; empty: auto (or a fraction of T_R, below)
  std::optional<double> dt_rayleigh;        // -, `dt: F rayleigh`: F times the Rayleigh time
  // s, the step the bed is prepared (filled, settled) with; empty: dt. Part of the recipe
  // instead of dt, so runs at other steps share one prepared bed (time-step studies).
  std::optional<double> prepare_dt;
  SourceLocation prepare_dt_where;
  // -, coarse graining: every sphere of the fill and of the solid streams alpha times larger,
  // the materials kept (Bierwisch et al. 2009, docs/physics.md "Coarse graining"); the radii
  // above are already scaled.
  double coarse_grain = 1.0;
  SourceLocation coarse_grain_where;
  SourceLocation dt_where;
  Vec3 bin_lo = Vec3::Zero();  // m, inner corner of the soil bin
  Vec3 bin_hi = Vec3::Zero();  // m
  std::string wall_material;
  SourceLocation wall_where;
  // bin.walls: floor: only the floor is a wall (SPEC M4's field plate); what crosses the
  // bin's sides leaves the domain, counted (State::removed_mass), instead of bouncing back.
  bool floor_only = false;
  // bin.walls: periodic_y: the floor and the x walls; the bin's y range repeats (SPEC M2's
  // strip, dem/periodic.h): what leaves one side enters at the other.
  bool periodic_y = false;
  std::optional<FillSpec> fill;
  std::optional<TubeSpec> tube;    // instead of fill: a bonded straw and the like
  std::optional<BondsSpec> bonds;  // absent: no bonds, nothing allocated for them
  std::optional<LiquidModelSpec> liquid;
  std::optional<AirDragSpec> drag;  // absent: no air drag
  std::vector<SourceSpec> sources;
  std::vector<ClampSpec> clamps;        // none: nothing held
  std::vector<TemplateSpec> templates;  // rigid clumps (none: nothing allocated)
  std::vector<StrewSpec> strew;         // clumps laid on the bed when it is prepared
  std::string file;                     // where the settled bed is kept ("" = nowhere)
  SourceLocation file_where;
  // Overlap (of the radii sum) beyond which a run stops as blown up. Why 0.5: soft soils hit
  // at tool speeds overlap physically by 0.2 (Hertz, M1 soil at 5 m/s); a blow-up goes far
  // past 0.5 within steps.
  double max_overlap = 0.5;
  // m/s, the speed past which a particle counts as blown up; 0: the engine's default (ten
  // times the fall from the domain's top plus 10 m/s, or three times a source's speed).
  double max_speed = 0.0;
  // m, the neighbour lists' Verlet skin; 0: a quarter of the smallest radius. Only cost:
  // a list is exact for any skin (rebuilt when a particle moved half of it).
  double skin = 0.0;
  // Every particle material's density times this, gravity on the bed over it (quasi-static
  // studies, docs/bonds.md): the particles' weights stay, their inertia grows s times.
  double density_scale = 1.0;
  SourceLocation density_scale_where;
};

}  // namespace tilth::scene
