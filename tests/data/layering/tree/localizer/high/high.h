#pragma once
#include "localizer/high/internal/detail.h"
#include "localizer/low/low.h"
