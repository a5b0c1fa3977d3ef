add_subdirectory(mpsSolver)
