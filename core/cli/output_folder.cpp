#include "cli/output_folder.hpp"

#include "cli/usage_error.hpp"
#include "io/output_path.hpp"

namespace aolab {

void require_output_folder(const std::filesystem::path& folder) {
  if (const std::optional<std::string> problem = folder_problem(folder))
    throw UsageError("--out '" + folder.string() + "': cannot write there: " + *problem);
}

}  // namespace aolab
