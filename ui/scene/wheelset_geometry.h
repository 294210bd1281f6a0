#pragma once
// Surface geometry of a wheelset, as VTK poly data in its own frame (the track's: track_geometry.h).
// Shapes are schematic but to scale: a wheel with a conical tread of the scenario's conicity and a
// flange, and an axle with journals.
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace railflex::scene {

// One wheel in the wheelset frame (x forward, y along the axle to the left, z up; origin at the
// axle centre). The contact point of the tread (radius r0) is at lateral position y_contact; the
// flange is on the track side of it. `left` puts the wheel at +y_contact, else at -y_contact.
vtkSmartPointer<vtkPolyData> wheelSurface(double r0, double conicity, double y_contact, bool left);

// Axle with journals, along y, centred at the origin.
vtkSmartPointer<vtkPolyData> axleSurface(double length);

}  // namespace railflex::scene
