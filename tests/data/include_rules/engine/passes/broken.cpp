#include "engine/scene/camera.hpp"
