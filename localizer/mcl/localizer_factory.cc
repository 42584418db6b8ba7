// The localizer factory: one row per algorithm.
#include "localizer/mcl/localizer_factory.h"

#include <functional>
#include <stdexcept>
#include <utility>

#include "localizer/coag/coag_model.h"
#include "localizer/common/input_error.h"
#include "localizer/place_recognition/place_database.h"

namespace simloc {
namespace {

using Maker = std::function<std::unique_ptr<Localizer>(const LocalizerSpec&, std::shared_ptr<const Map>)>;

struct Algorithm {
  const char* name;
  Maker make;
};

// Adding an algorithm: its params in LocalizerSpec, and a row here.
const std::vector<Algorithm>& Algorithms() {
  static const std::vector<Algorithm> table = {
      {"mcl",
       [](const LocalizerSpec& spec, std::shared_ptr<const Map> map) -> std::unique_ptr<Localizer> {
         return std::make_unique<MclLocalizer>(std::move(map), spec.mcl);
       }},
      {"coag",
       [](const LocalizerSpec& spec, std::shared_ptr<const Map> map) -> std::unique_ptr<Localizer> {
         auto model = std::make_unique<CoagModel>(map, spec.mcl.beam, spec.coag);
         return std::make_unique<MclLocalizer>(std::move(map), spec.mcl, std::move(model));
       }},
      {"active_mcl",
       [](const LocalizerSpec& spec, std::shared_ptr<const Map> map) -> std::unique_ptr<Localizer> {
         spec.active.ValidateOrThrow();
         auto localizer = std::make_unique<MclLocalizer>(std::move(map), spec.mcl);
         localizer->SetSensingPolicy(std::make_unique<ActiveTiltPolicy>(spec.active));
         return localizer;
       }},
      {"c2f",
       [](const LocalizerSpec& spec, std::shared_ptr<const Map> map) -> std::unique_ptr<Localizer> {
         auto db = std::make_shared<const PlaceDatabase>(LoadPlaceDatabase(spec.c2f.database_file, "database"));
         return std::make_unique<CoarseToFineLocalizer>(std::move(map), spec.mcl, spec.c2f, std::move(db));
       }},
      {"mixture",
       [](const LocalizerSpec& spec, std::shared_ptr<const Map> map) -> std::unique_ptr<Localizer> {
         return std::make_unique<MixtureMclLocalizer>(std::move(map), spec.mcl, spec.mixture);
       }},
  };
  return table;
}

}  // namespace

std::vector<std::string> KnownLocalizerAlgorithms() {
  std::vector<std::string> names;
  for (const Algorithm& a : Algorithms()) names.emplace_back(a.name);
  return names;
}

std::unique_ptr<Localizer> MakeLocalizer(const LocalizerSpec& spec, std::shared_ptr<const Map> map) {
  if (!map) throw std::invalid_argument("MakeLocalizer: map must not be null");
  for (const Algorithm& a : Algorithms())
    if (spec.algorithm == a.name) return a.make(spec, std::move(map));
  std::string known;
  for (const std::string& name : KnownLocalizerAlgorithms()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("", 0, "algorithm", "unknown localizer algorithm '" + spec.algorithm + "' (known: " + known + ")");
}

}  // namespace simloc
