#pragma once
// Inside the toolkit only (not installed): what the renderer, the tests and the tools reach in a Ui beyond its
// public API. An application has include/glint/Ui.h; nothing here is API, and any of it may change.
#include <glint/Ui.h>

#include "widgets/frame_description.h"
#include "widgets/ui_tree.h"

namespace glint {

struct UiInternals {
    // The widget tree behind `ui`, for tests and tools that inspect or drive it directly. reload() replaces it.
    static UiTree& tree(Ui& ui) { return *ui.tree_; }
    static const UiTree& tree(const Ui& ui) { return *ui.tree_; }

    // What the renderer draws: lays `ui` out for a framebuffer of `size` (as Ui::layout) and describes its frame
    // into `frame` in framebuffer pixels, reusing the storage `frame` holds. The lighting's part of the settings is
    // left as it was.
    static void prepareFrame(Ui& ui, PixelSize size, float devicePixelRatio, FrameDescription& frame);
};

}  // namespace glint
