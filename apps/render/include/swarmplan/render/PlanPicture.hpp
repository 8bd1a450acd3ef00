#pragma once
// PlanPicture: draws a Plan (the field, its rocks, the parts in distinct colours, the coverage
// paths, the collection zone and the rovers' start poses) with a caption stating the method,
// the rover count and the certificate (area and work imbalance, union error, coverage). Field
// frame, metres, y up. The format follows the extension: .png or .svg (InputError otherwise).
// The file is written to a temporary and renamed: all or nothing. Stateless; thread-safe as
// long as two calls do not write the same path.

#include <string>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/planners/plan/Plan.hpp"

namespace swarmplan {

struct PlanPictureOptions {
  int widthPx = 1000;         ///< picture width; the height follows the field's aspect
  bool drawPaths = true;      ///< the coverage paths
  bool labelParts = true;     ///< "P<part> R<rover>" at each part's first piece
  std::vector<Pose2> starts;  ///< rover start poses, indexed by rover (empty: none drawn)
};

/// Draws `plan` into `path` (.png or .svg). Throws InputError for another extension, a bad
/// width or a file that cannot be written.
void savePlanPicture(const Plan& plan, const std::string& path,
                     const PlanPictureOptions& options = {});

/// The two caption lines drawn under the picture (also useful for logs).
[[nodiscard]] std::vector<std::string> planPictureCaption(const Plan& plan);

}  // namespace swarmplan
