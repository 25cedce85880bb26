#include "couple/region_mass.h"

namespace tilth::couple {

double mass_in_box(const dem::State& bed, const Iso3& to_box, const dem::Box& box) {
  double total = 0.0;
  for (std::size_t i = 0; i < bed.n; ++i) {
    const Vec3 p = to_box * Vec3(bed.x[i], bed.y[i], bed.z[i]);
    if (box.contains(p.x(), p.y(), p.z())) total += bed.mass[i];
  }
  return total;
}

}  // namespace tilth::couple
