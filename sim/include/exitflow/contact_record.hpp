// One touching contact as the contacts stage records it (contacts.hpp; Record = true, on the steps
// whose forces are written or energies measured): what the writers (output.hpp) and the energies
// (measure.hpp) read.
#pragma once

namespace exitflow {

struct ContactRecord {
  int i, j;        // bodies; j < 0 is the wall -1 - j
  double cx, cy;   // m, contact point
  double nx, ny;   // unit normal from j to i
  double fn, ft;   // N, normal (> 0 repels) and tangential force on i
  double delta;    // m, overlap
  double xi;       // m, tangential spring
};

}  // namespace exitflow
