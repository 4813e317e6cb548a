cmake_minimum_required(VERSION 3.18)
project(ahcc_native LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(AHCC_WERROR "Treat compiler warnings as errors" OFF)
option(AHCC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(AHCC_AVX2 "Compile the AVX2 kernels (selected at run time when the CPU has AVX2)" ON)
option(AHCC_AVX512 "Compile the AVX-512 kernels (selected at run time when the CPU has AVX-512 F/BW/VL)" ON)
option(AHCC_ROS_NODE "Build the C++ ROS 1 node ahcc_ros_node when roscpp and the message packages are found" ON)

find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# Results must match OpenCV's x86-64 builds bit for bit: no fused multiply-add, no fast-math.
set(AHCC_FP_FLAGS -ffp-contract=off -fno-fast-math)
set(AHCC_WARN_FLAGS -Wall -Wextra -Wconversion)
if(AHCC_WERROR)
  list(APPEND AHCC_WARN_FLAGS -Werror)
endif()

add_library(ahcc_kernels STATIC
  cpp/src/engine/integral.cpp
  cpp/src/engine/resize.cpp
  cpp/src/engine/group_rectangles.cpp
  cpp/src/engine/grid_parts.cpp
  cpp/src/engine/cascade.cpp
  cpp/src/engine/cascade_scalar.cpp
  cpp/src/engine/cpu_features.cpp
  cpp/src/pipeline/hsv_mask.cpp
  cpp/src/pipeline/median_value.cpp
  cpp/src/pipeline/hough.cpp
  cpp/src/pipeline/field_mask.cpp
  cpp/src/pipeline/morphology.cpp
  cpp/src/pipeline/run_labels.cpp
  cpp/src/pipeline/pipeline.cpp
  cpp/src/pipeline/candidates.cpp
  cpp/src/pipeline/colour_lut.cpp
  cpp/src/stream/plan.cpp
  cpp/src/stream/tracker.cpp
  cpp/src/stream/latency.cpp
  cpp/src/train/train_features.cpp
  cpp/src/train/train_boost.cpp
  cpp/src/train/train_cascade.cpp
)
if(AHCC_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(ahcc_kernels PRIVATE cpp/src/engine/cascade_avx2.cpp cpp/src/engine/integral_avx2.cpp cpp/src/engine/resize_avx2.cpp
    cpp/src/pipeline/hsv_mask_avx2.cpp cpp/src/pipeline/colour_lut_avx2.cpp cpp/src/train/train_search_avx2.cpp)
  set_source_files_properties(cpp/src/engine/cascade_avx2.cpp cpp/src/engine/integral_avx2.cpp cpp/src/engine/resize_avx2.cpp
    cpp/src/pipeline/hsv_mask_avx2.cpp cpp/src/pipeline/colour_lut_avx2.cpp cpp/src/train/train_search_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
  target_compile_definitions(ahcc_kernels PRIVATE AHCC_HAVE_AVX2=1)
  if(AHCC_AVX512)
    target_sources(ahcc_kernels PRIVATE cpp/src/pipeline/hsv_mask_avx512.cpp cpp/src/train/train_search_avx512.cpp)
    set_source_files_properties(cpp/src/pipeline/hsv_mask_avx512.cpp cpp/src/train/train_search_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mno-fma")
    target_compile_definitions(ahcc_kernels PRIVATE AHCC_HAVE_AVX512=1)
  endif()
endif()
target_include_directories(ahcc_kernels PUBLIC cpp/include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ahcc_kernels PUBLIC ${OpenCV_LIBS})
target_compile_options(ahcc_kernels PRIVATE ${AHCC_WARN_FLAGS} ${AHCC_FP_FLAGS})

pybind11_add_module(_core MODULE
  cpp/src/bindings/module.cpp
  cpp/src/bindings/bind_cascade.cpp
  cpp/src/bindings/bind_image.cpp
  cpp/src/bindings/bind_color.cpp
  cpp/src/bindings/bind_hough.cpp
  cpp/src/bindings/bind_field.cpp
  cpp/src/bindings/bind_pipeline.cpp
  cpp/src/bindings/bind_train.cpp
  cpp/src/bindings/bind_stream.cpp
)
target_link_libraries(_core PRIVATE ahcc_kernels)
target_compile_options(_core PRIVATE ${AHCC_WARN_FLAGS})

if(AHCC_SANITIZE)
  foreach(t ahcc_kernels _core)
    target_compile_options(${t} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${t} PRIVATE -fsanitize=address,undefined)
  endforeach()
endif()

install(TARGETS _core DESTINATION ahcc_native)

# The C++ ROS 1 node (cpp/src/stream/ros_node.cpp): built when Debian's roscpp and message packages are
# installed (apt-get install libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev),
# skipped with a message otherwise; installed beside the package's scripts (the venv's bin/).
if(AHCC_ROS_NODE)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(ROS1 QUIET IMPORTED_TARGET roscpp sensor_msgs geometry_msgs std_msgs)
  endif()
  if(ROS1_FOUND)
    add_executable(ahcc_ros_node cpp/src/stream/ros_node.cpp)
    target_link_libraries(ahcc_ros_node PRIVATE ahcc_kernels PkgConfig::ROS1)
    target_compile_options(ahcc_ros_node PRIVATE -Wall -Wextra)
    if(DEFINED SKBUILD_SCRIPTS_DIR)
      install(TARGETS ahcc_ros_node DESTINATION ${SKBUILD_SCRIPTS_DIR})
    else()
      install(TARGETS ahcc_ros_node DESTINATION bin)
    endif()
    message(STATUS "ahcc_ros_node: built (roscpp ${ROS1_roscpp_VERSION})")
  else()
    message(STATUS "ahcc_ros_node: not built (roscpp or the message packages not found by pkg-config)")
  endif()
endif()
