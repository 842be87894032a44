#pragma once
// Fixture of CoreLayeringCatchesAnUpwardInclude: a low wing including a higher one.
#include "pendular/top.hpp"
