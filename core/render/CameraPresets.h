// The standard views of a model. The 1990 model's frames have X anterior, Y
// superior and Z lateral (right leg), in the root (pelvis) frame the scene is
// drawn in; each preset is named after the side the camera looks from.
#pragma once

#include <string>

class vtkRenderer;

namespace reconsim::render {

enum class View { Fitted, Anterior, Posterior, Lateral, Medial, Superior, Inferior };

// "fitted", "anterior", ...; std::invalid_argument otherwise.
View parse_view(const std::string& name);

// Where the camera looks from (unit vector from the focal point) and which way is
// up on the screen, in the root frame. Superior and inferior views put anterior
// up; fitted is an anterolateral view from slightly above.
void view_directions(View view, double from[3], double up[3]);

// Points the renderer's camera along the view and fits `bounds` (xmin, xmax,
// ymin, ymax, zmin, zmax) snugly into the window, whatever its aspect.
void apply_view(vtkRenderer* renderer, View view, const double bounds[6]);

}  // namespace reconsim::render
