// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "internal/written_crust.h"

namespace powercrust::internal {

// Two sheets that come closer than the clearance without touching (float
// rounding puts a corner a fraction of a step from a plane), or cross by
// less than a float step, are pushed apart. A pair whose move makes a new
// contact is not moved; a few rounds while that helps. The crust is as
// written on return. `contacts`: those of the crust as it is, on return
// those of the crust as pushed.
void separate_near_sheets(Crust& crust, const Written& as_written, double clearance, Contacts& contacts);

}  // namespace powercrust::internal
