# Every dependency is a Debian package installed by scripts/setup,
# exposed here as an imported target.
find_package(PkgConfig REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)

# PETSc's pkg-config file lacks MPI's include path; MPI::MPI_CXX supplies it.
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
# The OpenMPI flavour of HDF5, the one PETSc pulls in, so that the binary
# links a single HDF5.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(muparser REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(GTest REQUIRED)
# CGAL 5.5 is header-only; its exact predicates need GMP/MPFR, which the
# CGAL::CGAL target links.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
