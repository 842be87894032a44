#pragma once
// Fixture of CoreLayeringCatchesAnUpwardInclude.
#include "pendular/bottom.hpp"
