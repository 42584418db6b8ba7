#include <yaml-cpp/yaml.h>

#include "localizer/high/high.h"
#include "localizer/high/internal/detail.h"
#include "localizer/high/other.h"
#include "localizer/low/low.h"
#include <boost/any.hpp>
#include "top_local.h"
