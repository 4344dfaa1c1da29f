# Animation: centripetal Catmull-Rom splines with arc-length
# reparameterisation, ease-in/out speed profiles, keyframed camera paths and
# the blend between two camera poses.
target_sources(fovea_engine PRIVATE
  camera_path.cpp
  camera_pose.cpp
  centripetal_spline.cpp
  speed_profile.cpp)
