// layout.h — small helpers so that controls wrap instead of clip in narrow panels (1024x640).
//
// Contract
// - same_line_if_fits(w): the next item goes beside the last one only when `w` pixels fit there
//   (before the window's content edge), else it starts a line of its own.
// - The *_width() functions give an item's natural width in the current style and font.
// - wrapped_disabled() is TextDisabled that wraps at the window's edge.
// - pressed(): the one key test every panel uses.
#pragma once

#include <imgui.h>

namespace hdcg::viz {

void same_line_if_fits(float width);
float checkbox_width(const char* label);
float button_width(const char* label);        // ImGui::Button
float small_button_width(const char* label);  // ImGui::SmallButton
float combo_width(const char* preview);       // the preview, the arrow and the frame padding
void wrapped_disabled(const char* text);
bool pressed(ImGuiKey key, bool repeat = false);  // the key went down this frame (repeat: or repeats while held)

}  // namespace hdcg::viz
