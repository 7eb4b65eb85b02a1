# Debian 12 packages: libeigen3-dev, libtbb-dev, libxsimd-dev, liberfa-dev,
# libpugixml-dev, nlohmann-json3-dev, libhdf5-dev (plus libbenchmark-dev and catch2 for bench/ and tests/). cmake/setup.sh
# installs whichever are missing.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(xsimd 8.1 REQUIRED)

# ERFA (the IAU SOFA routines under a free licence) ships only a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWARMPROP_ERFA REQUIRED IMPORTED_TARGET erfa)

# pugixml: the XML form of CCSDS OMM (src/elsets/omm_xml.cpp).
find_package(pugixml 1.13 REQUIRED)

# nlohmann-json (header-only): the JSON form of OMM (src/elsets/omm_json.cpp).
find_package(nlohmann_json 3.11 REQUIRED)

# HDF5 (C API): the CLI's .h5 trajectories (src/cli/trajectory_hdf5.cpp) and
# the test that reads them back; not a dependency of the installed library.
# Through pkg-config (Debian's hdf5.pc, the serial build): FindHDF5 would
# need the C language enabled in the project.
pkg_check_modules(SWARMPROP_HDF5 REQUIRED IMPORTED_TARGET hdf5)
