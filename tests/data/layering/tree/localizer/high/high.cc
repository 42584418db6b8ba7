#include "localizer/high/high.h"

#include <yaml-cpp/yaml.h>

#include "sim/world/world_description.h"
