target_sources(fovea_engine PRIVATE
  buffer_pool.cpp
  executor.cpp
  graph_dump.cpp
  history.cpp
  pass_kind.cpp
  render_graph.cpp
  texture_desc.cpp
  texture_pool.cpp)
