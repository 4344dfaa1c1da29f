#include <GLFW/glfw3.h>
#include "tools/cli.hpp"
