// Skeleton: the operations issue implements the operations; until then every op is refused.
#include <nlohmann/json.hpp>

#include "burin/core/error.hpp"
#include "burin/core/ops.hpp"

namespace burin {

std::vector<HatchingShape> replay_ops(HatchingShape base, const nlohmann::json& ops,
                                      const Scene& /*scene*/, const std::string& file,
                                      const std::string& json_path,
                                      const std::string& /*scene_dir*/) {
  if (!ops.is_array()) throw InputError(file, json_path, "expected an array of operations");
  if (!ops.empty()) throw InputError(file, json_path + "/0", "operations are not supported yet");
  return {std::move(base)};
}

bool ops_create_shape(const nlohmann::json& ops) {
  if (!ops.is_array() || ops.empty() || !ops[0].is_object()) return false;
  const auto it = ops[0].find("op");
  return it != ops[0].end() && it->is_string() &&
         (*it == "create_from_strokes" || *it == "create_from_curve");
}

}  // namespace burin
