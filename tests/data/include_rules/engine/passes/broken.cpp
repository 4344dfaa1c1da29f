#include "engine/scene/camera.hpp"
#include "engine/graph/render_graph.hpp"
