#pragma once
// The field's unevenness at metre wavelengths, as ISO 8608 classes road and
// terrain profiles: the swells that roll and pitch the tractor and the
// implement, and so tilt the laser's beam (400 mm above the soil, one
// degree moves its spot 7 mm), on top of the soil's clod-scale roughness
// (terrain.hpp). docs/models.md, "The field's unevenness".

#include <cstdint>

#include "sim/field/elevation_model.hpp"
#include "sim/field/unevenness_class.hpp"

namespace rowsim::field {

// A class's displacement PSD at n0 = 0.1 cycle/m, the class's geometric
// mean (ISO 8608: A 16, B 64, C 256, D 1024, E 4096 x 1e-6 m^3) [m^3]; 0
// for kNone.
double unevennessPsd_m3(UnevennessClass unevenness);

struct UnevennessSpec {
  // Gd(n) = psd_m3 (n / 0.1 cycle/m)^-2, ISO 8608's waviness 2 [m^3, >= 0].
  double psd_m3 = 0.0;
  // The band drawn: from wavelength_min_m (shorter is the soil's roughness)
  // to wavelength_max_m (longer only lifts the machine as a whole) [m, 0 <
  // wavelength_min_m < wavelength_max_m].
  double wavelength_min_m = 0.5;
  double wavelength_max_m = 20.0;
  int waves = 200;  // plane waves summed [-, >= 1]
  // The grid the surface is held on, then interpolated bilinearly: the
  // field's extent [m, world] and a spacing of at most a fifth of
  // wavelength_min_m [m, > 0].
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
  double spacing_m = 0.1;
};

// The height variance of the band [m^2]: the integral of Gd(n) over n from
// 1 / wavelength_max_m to 1 / wavelength_min_m,
//   psd_m3 n0^2 (wavelength_max_m - wavelength_min_m).
double unevennessVariance_m2(const UnevennessSpec& spec);

// One surface of the spec, drawn from `seed`: the sum of spec.waves plane
// waves whose spatial frequencies n_i are spaced evenly in log n over the
// band, wave i carrying Gd(n_i) dn_i of the variance (amplitude
// sqrt(2 Gd(n_i) dn_i)), travelling in a direction and with a phase drawn
// uniformly. Its mean square over a large area is unevennessVariance_m2
// (the amplitudes' half squares sum to the band's integral to within the
// midpoint rule's error); its spectrum over |n| is ISO 8608's and, the
// directions being uniform, it is isotropic, so that a line along the row
// and the two wheel tracks 1 m apart see it alike. Heights in metres about
// zero, on a grid x_min_m .. x_max_m by y_min_m .. y_max_m (one spacing
// beyond each end at most). Throws std::invalid_argument naming the field
// ("UnevennessSpec.spacing_m") when the spec is out of range.
ElevationModel generateUnevenness(const UnevennessSpec& spec, std::uint64_t seed);

}  // namespace rowsim::field
