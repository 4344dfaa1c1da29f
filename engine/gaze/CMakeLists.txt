# Gaze: devices (mouse, trace, synthetic observer, Gazepoint Open Gaze,
# Pupil Labs Core), the filters that make a frame's Gaze, calibration check.
target_sources(fovea_engine PRIVATE
  calibration_check.cpp
  device_spec.cpp
  fovea_widening.cpp
  gaze_filter.cpp
  gaze_sample.cpp
  gaze_tracker.cpp
  ivt_classifier.cpp
  mouse_device.cpp
  one_euro_filter.cpp
  opengaze_device.cpp
  opengaze_protocol.cpp
  pupil_device.cpp
  pupil_protocol.cpp
  sample_queue.cpp
  streaming_device.cpp
  synthetic_observer.cpp
  tcp_socket.cpp
  trace_device.cpp
  trace_file.cpp)
# ZeroMQ + msgpack stay private to the Pupil client; no header of ours includes them.
# msgpack is header-only: nothing of it is linked, so an installed fovea does
# not ask its users for it; libzmq is linked.
target_link_libraries(fovea_engine PRIVATE cppzmq $<BUILD_INTERFACE:msgpackc-cxx>)
