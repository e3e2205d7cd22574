// tree_view.h — a parse tree, as an indented outline and as a drawn tree.
#pragma once

#include <imgui.h>

#include "core/language.h"

namespace hdcg::viz {

void tree_outline(const Phrase& root);             // ImGui tree nodes: label, text, groundings, rules
void tree_drawing(const Phrase& root, ImVec2 size);  // boxes and edges on the window's draw list (one item)

}  // namespace hdcg::viz
