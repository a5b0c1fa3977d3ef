# Debian's SuiteSparse 5.12 ships no CMake config: find the headers under
# suitesparse/ and the libraries by hand. Defines SuiteSparse::SuiteSparse.
find_path(SUITESPARSE_INCLUDE_DIR NAMES umfpack.h cholmod.h PATH_SUFFIXES suitesparse)
find_library(UMFPACK_LIBRARY NAMES umfpack)
find_library(CHOLMOD_LIBRARY NAMES cholmod)
find_library(AMD_LIBRARY NAMES amd)
find_library(COLAMD_LIBRARY NAMES colamd)
find_library(SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseByHand
  REQUIRED_VARS SUITESPARSE_INCLUDE_DIR UMFPACK_LIBRARY CHOLMOD_LIBRARY
                AMD_LIBRARY COLAMD_LIBRARY SUITESPARSECONFIG_LIBRARY)

if(SuiteSparseByHand_FOUND AND NOT TARGET SuiteSparse::SuiteSparse)
  add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
  set_target_properties(SuiteSparse::SuiteSparse PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES
      "${UMFPACK_LIBRARY};${CHOLMOD_LIBRARY};${AMD_LIBRARY};${COLAMD_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()
