// Names of the message enums, as they appear in metrics.json and the logs.
#include "localizer/common/messages.h"

namespace simloc {

const char* EstimateStatusName(EstimateStatus status) {
  switch (status) {
    case EstimateStatus::kTracking: return "tracking";
    case EstimateStatus::kUncertain: return "uncertain";
    case EstimateStatus::kLost: return "lost";
  }
  return "unknown";
}

}  // namespace simloc
