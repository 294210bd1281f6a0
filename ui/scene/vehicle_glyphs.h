#pragma once
// Drawn symbols of the vehicle's connections. Springs and dampers are lines between their two attachment
// points (a coil for a spring, a straight thick segment for a damper, both for a series spring-damper),
// re-posed every frame by moving the points of one poly data of fixed size. Bushings, friction dampers,
// bump stops and joints are small solid markers placed at their point (cube, block, ball).
#include <string>

#include <vtkSmartPointer.h>
#include <Eigen/Core>

class vtkPolyData;

namespace railflex::scene {

enum class GlyphShape { Coil, Damper, CoilAndDamper, Cube, Block, Ball };

// The shape drawn for a force element of `type` (a point-to-point element with damping only is a damper).
GlyphShape forceElementShape(const std::string& type, double stiffness, double damping);
bool isLineGlyph(GlyphShape shape);

// Line glyphs: made once, then posed between a and b (track frame, metres).
vtkSmartPointer<vtkPolyData> makeLineGlyph(GlyphShape shape);
void poseLineGlyph(GlyphShape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, vtkPolyData* glyph);

// Marker glyphs, centred at the origin (the actor is moved to the point).
vtkSmartPointer<vtkPolyData> makeMarkerGlyph(GlyphShape shape);

}  // namespace railflex::scene
