// The analytic PUMA frame of the collapsed task (paper Section 6, eq. 12-13): the rotation whose
// first rows are the degenerate directions of the active singularities, for collapseTask.
#pragma once

#include "opspace/math/collapse.hpp"
#include "opspace/puma/singularity_set.hpp"

namespace opspace {

/// Analytic PUMA frame of eq. 12-13 for the directions of `flags` (SingularityFlag bits):
/// T = diag(R_t^T, R_r^T). Rows 0 (and 1) of R_t^T: y of {1} and/or x_B, Gram-Schmidt'd when
/// both (head first); row 0 of R_r^T (task row 3): x of {4}. Other rows complete the bases.
/// Weights: w_head, w_elbow, w_wrist on those rows (other rows 0). With head and elbow both
/// partly blended, the two weights are merged into the plane they span so that the blend stays
/// continuous (see the .cpp). mu: mu_t on rows 0-2, mu_r on rows 3-5.
void pumaCollapseSpec(const SingularitySet& set, unsigned flags, double w_head, double w_elbow,
                      double w_wrist, double mu_t, double mu_r, CollapseSpec& spec);

}  // namespace opspace
