// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqFFDMoveHandlePropertyWidget
 * @brief   The 3D handle of FFD Move Control Points: at the chosen points, with the falloff.
 *
 * The panel widget "FFDMoveHandle" of the proxy FFDMoveControlPoints (property group functions
 * WorldPosition = HandlePosition and Input, as ParaView's "InteractiveHandle"). It is ParaView's
 * point handle (pqHandlePropertyWidget) with three additions:
 * - the handle goes to the chosen points: after an update whose ChosenCenter differs from
 *   HandleOrigin (other points were chosen: a new selection, other ids), HandleOrigin becomes
 *   ChosenCenter and HandlePosition ChosenCenter + (HandlePosition - HandleOrigin), so the
 *   displacement is kept and nothing jumps; the handle then sits where the chosen points'
 *   centroid went;
 * - the falloff shows: while the handle shows, a wireframe sphere of radius FalloffRadius
 *   follows it, during a drag too (a display-only SphereWidgetRepresentation);
 * - the handle stays visible: ParaView 5.11's interactive widgets forget that they were shown
 *   when another filter's panel is shown, and come back hidden; this one comes back as the
 *   user left it.
 * It reads the proxy's properties HandleOrigin, ChosenCenter, NumberOfChosenPoints and
 * FalloffRadius by name.
 */

#ifndef pqFFDMoveHandlePropertyWidget_h
#define pqFFDMoveHandlePropertyWidget_h

#include "pqHandlePropertyWidget.h"

#include "vtkSmartPointer.h"

class vtkSMProxy;

class pqFFDMoveHandlePropertyWidget : public pqHandlePropertyWidget
{
  Q_OBJECT
  typedef pqHandlePropertyWidget Superclass;

public:
  pqFFDMoveHandlePropertyWidget(
    vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFFDMoveHandlePropertyWidget() override;

  void setView(pqView* view) override;
  void hideEvent(QHideEvent* event) override;

protected Q_SLOTS:
  void updateWidgetVisibility() override;

private Q_SLOTS:
  void placeAtChosenPoints();
  void updateFalloffSphere();

private:
  Q_DISABLE_COPY(pqFFDMoveHandlePropertyWidget);
  void showFalloffSphereIn(pqView* view, bool show);

  vtkSmartPointer<vtkSMProxy> FalloffSphere;
};

#endif
