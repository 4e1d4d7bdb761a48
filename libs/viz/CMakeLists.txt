# OpenCV is private to motid_viz: no public header includes it, so the libraries and apps that do
# not draw pictures never link it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

motid_add_library(viz
  SOURCES src/annotations.cc src/axis_labels.cc src/camera.cc src/canvas.cc src/color.cc src/image.cc src/plot.cc
          src/render.cc src/ticks.cc src/video.cc
  PUBLIC_DEPS motid::cmtm
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

if(MOTID_BUILD_TESTS)
  # The tests read the pictures and videos back with OpenCV and test the tick rules of src/ticks.h.
  motid_add_test(viz_test
    SOURCES tests/axis_labels_test.cc tests/camera_test.cc tests/image_test.cc tests/plot_test.cc
            tests/render_test.cc tests/ticks_test.cc tests/video_test.cc tests/test_util.cc
    DEPS motid::viz motid::cmtm opencv_core opencv_imgcodecs opencv_videoio)
  target_include_directories(viz_test PRIVATE src)
endif()
