#pragma once
// Draws a Ui lit by a Lighting into a backend's framebuffer: an HDR pass for the widgets, then tone mapping,
// sRGB encoding and dithering into the 8-bit target.
#include <glint/Export.h>
#include <glint/Image.h>
#include <glint/Lighting.h>
#include <glint/RenderBackend.h>
#include <glint/Result.h>
#include <glint/Ui.h>

#include <memory>
#include <string>
#include <vector>

namespace glint {

class GLINT_API Renderer {
public:
    // Needs the backend's context current; compiles the embedded shaders (errors name the shader and line).
    static Result<std::unique_ptr<Renderer>> create(RenderBackend& backend);

    // Lays the UI out at the framebuffer's size and draws one frame. Uploads the lighting maps only when
    // Lighting has published a new set since the last frame.
    // Fails, naming the context and issuing no GL call with the renderer's objects, when no context is current or
    // the current one is not the context the renderer was created in (destroyed or replaced), and for good once
    // the driver reports that context reset (GL_KHR_robustness). The Ui and Lighting hold no GL state: a new
    // Renderer over the new context draws the same frame.
    Result<bool> render(Ui& ui, const Lighting& lighting);
    // The same, but only when the frame would differ from the last one this renderer drew: a change in what the
    // widgets draw (a property, a state, a transition's step, the layout), the map set, the orientation, the
    // framebuffer's size, the display settings or the overlay. Returns whether it drew. A loop that presents
    // only drawn frames leaves an idle UI's last frame on screen and spends no GPU time on it.
    Result<bool> renderIfChanged(Ui& ui, const Lighting& lighting);
    // When only some widgets changed, renderIfChanged draws the scene again only where they were and are (and
    // whatever reads those pixels: glass over them, guarded text); bloom and the post pass cover the whole frame.
    // The share of the frame's pixels the last drawn frame's scene took: 1 for a whole frame.
    float lastRedrawnShare() const;
    // How many times the last drawn frame captured what is behind glass: one for every glass that nothing drawn
    // since the capture touched within its reads, another where glass lies over (or within the blur of) glass
    // drawn before it; 0 without glass. Summed over the parts renderIfChanged draws again.
    int lastBackdropCaptures() const;

    // Lines of text drawn over the UI at its top-left, behind a legibility backing (the viewer's diagnostics and
    // frame statistics); an empty list draws none.
    void setOverlayText(std::vector<std::string> lines);
    // An 8-bit sRGB image drawn over the UI at its bottom-left corner, pixel for pixel (the viewer's map
    // inspector); an empty image draws none. Uploaded once per call, not per frame.
    void setOverlayImage(Rgba8Image image);

    // Forgets the pictures, material maps and meshes read so far, so that the next frame reads them from disk
    // again and is drawn whole; a file that still cannot be read is reported again. A live editor calls it when
    // one of Ui::sourceFiles changed. Needs the renderer's context, as render does; without it, does nothing.
    void reloadFiles();

    // The backend's framebuffer as 8-bit sRGB, top row first; empty when render would fail for its context.
    Rgba8Image readPixels() const;

    // Deletes the renderer's GL objects when its context is current; otherwise only forgets them, since their
    // names may belong to another context now (destroy a renderer with its context current to free them).
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace glint
