// Fixture for IncludeLayers.cmake.
