// The list of controller types a scenario can name in `controller.type`.
// The first entry is the default.

#include "starling/control/controller_params.hpp"
#include "starling/control/external.hpp"
#include "starling/control/leader_tracking.hpp"
#include "starling/control/olfati_saber.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

std::vector<std::string_view> controller_types() { return {"starling", "olfati_saber", "leader_tracking", "external"}; }

std::unique_ptr<ControllerParams> make_controller_params(std::string_view type) {
  if (type == "starling") return std::make_unique<StarlingParams>();
  if (type == "olfati_saber") return std::make_unique<OlfatiSaberParams>();
  if (type == "leader_tracking") return std::make_unique<LeaderTrackingParams>();
  if (type == "external") return std::make_unique<ExternalParams>();
  return nullptr;
}

std::vector<std::string> parameter_keys(ControllerParams& params) {
  struct KeyCollector final : ParamVisitor {
    std::vector<std::string> keys;
    void number(std::string_view k, double&, Bound, std::string_view) override { keys.emplace_back(k); }
    void integer(std::string_view k, int&, Bound, std::string_view) override { keys.emplace_back(k); }
    void flag(std::string_view k, bool&, std::string_view) override { keys.emplace_back(k); }
    void choice(std::string_view k, int&, std::span<const std::string_view>, std::string_view) override {
      keys.emplace_back(k);
    }
    void interval(std::string_view k, Interval&, Bound, std::string_view) override { keys.emplace_back(k); }
    void text(std::string_view k, std::string&, std::string_view) override { keys.emplace_back(k); }
    void unsigned_integer(std::string_view k, std::uint64_t&, std::string_view) override { keys.emplace_back(k); }
    using ParamVisitor::choice;
  } collect;
  params.visit(collect);
  if (!params.profiles().empty()) collect.keys.emplace_back("profile");
  return collect.keys;
}

}  // namespace starling
