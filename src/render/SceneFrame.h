// SceneFrame: how a scene of characters (skeleton/scene/Scene.h) is framed
// and handed to the renderer: one render::Figure per drawn character, in
// its colour, all under one fit.
//
// sceneFit frames the whole scene the way fitFor frames one BVH figure: it
// is sized by the largest side of the box of every drawn character's first
// frame, centred across the up axis on where they are now and along it on
// their whole clips' box. For a scene of one character it is exactly that
// character's fitFor (the identity for a .skel model), so a scene of one
// draws the same pixels as the model alone.
//
// Joints and bones are drawn as thick, relative to the figures, as a lone
// figure's: the frame's fit.scale, which the renderer divides their radii
// by, is the scale a lone figure as large as the largest drawn one would be
// fitted with, not the whole scene's (the same for a scene of one), so a
// wide row does not draw thick, short figures.
#pragma once

#include "render/Camera.h"
#include "render/Frame.h"
#include "render/Lines.h"
#include "skeleton/scene/Scene.h"

namespace skel::render {

// The fit of the drawn characters (the identity when none is drawn, and
// for a scene of one .skel character).
Fit sceneFit(const Scene& scene, UpAxis up);

// The frame: a Figure for each drawn character, pointing at its scene
// matrices (the scene must outlive the frame and stay unchanged while it is
// drawn), its colour, no highlight; `fit`; the pivot after the fit: the
// root of a lone drawn character, else the centre of the drawn characters'
// box now.
Frame sceneFrame(const Scene& scene, const ViewState& view, int width, int height, const Fit& fit);

// Whether a scene has the ground by default: when a character's figure is
// a clip (groundByDefault), as for one figure.
bool sceneGroundByDefault(const Scene& scene);

// The ground under the scene as it stands, laid as composePicture lays it
// under one figure: under the lowest joint of the drawn characters' clips
// and poses, as wide as the larger box, centred under what is drawn, cells
// for `frame`'s fit. Nothing when no character is drawn.
void appendSceneGround(const Scene& scene, const Frame& frame, UpAxis up, LineList& lines);

}  // namespace skel::render
