# Every dependency is a Debian 12 package (scripts/setup.sh installs them); nothing is vendored or downloaded.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)          # header-only Boost.Math (chi-squared, t, F quantiles)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # real-input FFTs of the Welch spectrum (noise)
# Recorded-message logs: ROS 2 sqlite3 bags, MCAP chunks (zstd, lz4 frames), compressed text.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # fast CRC-32 of MCAP chunks
# ROS 1 bags through Debian's rosbag_storage. Its pkg-config file requires a ROS 1 pluginlib that Debian ships as
# the ROS 2 one (no pluginlib.pc, headers one folder deeper), so the include folders and libraries are named here.
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)
find_package(BZip2 REQUIRED)  # bz2 chunks, decompressed once by the bag check before rosbag reads them
foreach(ros_library roslz4 roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROS_${ros_library}_LIBRARY ${ros_library} REQUIRED)
  list(APPEND ROS1_LIBRARIES ${ROS_${ros_library}_LIBRARY})
endforeach()
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Imu.h REQUIRED)
find_path(PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader REQUIRED)
find_path(RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils REQUIRED)
find_path(AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp REQUIRED)
add_library(imutk_ros1 INTERFACE)
target_include_directories(imutk_ros1 SYSTEM INTERFACE ${ROSBAG_INCLUDE_DIR} ${SENSOR_MSGS_INCLUDE_DIR}
  ${PLUGINLIB_INCLUDE_DIR} ${CLASS_LOADER_INCLUDE_DIR} ${RCPPUTILS_INCLUDE_DIR} ${RCUTILS_INCLUDE_DIR}
  ${AMENT_INDEX_INCLUDE_DIR})
target_link_libraries(imutk_ros1 INTERFACE ${ROSBAG_STORAGE_LIBRARY} ${ROS1_LIBRARIES})

find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
add_library(imutk_fast_float INTERFACE)
target_include_directories(imutk_fast_float SYSTEM INTERFACE ${FAST_FLOAT_INCLUDE_DIR})

if(IMUTK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(IMUTK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
