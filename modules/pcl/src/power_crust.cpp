// SPDX-License-Identifier: GPL-3.0-or-later
// The one place pcl::PowerCrust is instantiated, for the common point types.
#define POWERCRUST_PCL_INSTANTIATING
#include "pcl/surface/impl/power_crust.hpp"

#define POWERCRUST_PCL_INSTANTIATE(T) template class powercrust::PowerCrust<T>;
POWERCRUST_PCL_POINT_TYPES(POWERCRUST_PCL_INSTANTIATE)
