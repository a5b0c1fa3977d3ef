// Fixture for IncludeLayers.cmake: io includes mps, a higher layer.
#include "mps/Model.hpp"
