# Every dependency comes from a Debian package (scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio freetype)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# The vector figures: cairo draws SVG and PDF with FreeType's DejaVu Sans.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
set(TANDEM_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH "Where DejaVuSans.ttf is (Debian's fonts-dejavu-core)")

# yaml-cpp 0.7's Debian config names its target yaml-cpp without a namespace.
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

# SUMO ships no CMake config: find its headers and libraries and wrap them.
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h REQUIRED)
find_library(SUMO_LIBSUMO_LIBRARY NAMES sumocpp REQUIRED)
find_library(SUMO_LIBTRACI_LIBRARY NAMES tracicpp REQUIRED)
find_program(SUMO_BINARY sumo REQUIRED)
find_program(NETCONVERT_BINARY netconvert)

add_library(Sumo::libsumo UNKNOWN IMPORTED)
set_target_properties(Sumo::libsumo PROPERTIES
  IMPORTED_LOCATION "${SUMO_LIBSUMO_LIBRARY}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}")
add_library(Sumo::libtraci UNKNOWN IMPORTED)
set_target_properties(Sumo::libtraci PROPERTIES
  IMPORTED_LOCATION "${SUMO_LIBTRACI_LIBRARY}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}")

if(TANDEM_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(TANDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
endif()
