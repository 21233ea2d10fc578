// SPDX-License-Identifier: BSD-3-Clause
#include "pqFFDMoveHandlePropertyWidget.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSMParaViewPipelineController.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMUncheckedPropertyHelper.h"

namespace
{
/// vtkSphereRepresentation's wireframe mode.
const int SphereAsWireframe = 1;
}

pqFFDMoveHandlePropertyWidget::pqFFDMoveHandlePropertyWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup* smgroup, QWidget* parentObject)
  : Superclass(smproxy, smgroup, parentObject)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();

  BEGIN_UNDO_EXCLUDE();
  vtkSMSessionProxyManager* pxm = model->findServer(smproxy->GetSession())->proxyManager();
  this->FalloffSphere.TakeReference(pxm->NewProxy("representations", "SphereWidgetRepresentation"));
  vtkNew<vtkSMParaViewPipelineController> controller;
  controller->InitializeProxy(this->FalloffSphere);
  vtkSMPropertyHelper(this->FalloffSphere, "Enabled").Set(0); // shown, never picked
  vtkSMPropertyHelper(this->FalloffSphere, "Visibility").Set(0);
  vtkSMPropertyHelper(this->FalloffSphere, "HandleVisibility").Set(0);
  vtkSMPropertyHelper(this->FalloffSphere, "Representation").Set(SphereAsWireframe);
  this->FalloffSphere->PrototypeOn(); // out of the undo stack, like the handle
  this->FalloffSphere->UpdateVTKObjects();
  END_UNDO_EXCLUDE();

  for (const char* name : { "HandlePosition", "FalloffRadius" })
  {
    vtkSMProperty* property = smproxy->GetProperty(name);
    pqCoreUtilities::connect(
      property, vtkCommand::UncheckedPropertyModifiedEvent, this, SLOT(updateFalloffSphere()));
    pqCoreUtilities::connect(
      property, vtkCommand::ModifiedEvent, this, SLOT(updateFalloffSphere()));
  }
  if (pqPipelineSource* source = model->findItem<pqPipelineSource*>(smproxy))
  {
    this->connect(source, SIGNAL(dataUpdated(pqPipelineSource*)), SLOT(placeAtChosenPoints()));
  }
}

pqFFDMoveHandlePropertyWidget::~pqFFDMoveHandlePropertyWidget()
{
  this->showFalloffSphereIn(this->view(), false);
}

void pqFFDMoveHandlePropertyWidget::setView(pqView* newView)
{
  pqView* old = this->view();
  this->Superclass::setView(newView);
  if (this->view() != old)
  {
    this->showFalloffSphereIn(old, false);
    this->showFalloffSphereIn(this->view(), true);
    this->updateFalloffSphere();
  }
}

void pqFFDMoveHandlePropertyWidget::showFalloffSphereIn(pqView* target, bool show)
{
  if (!target)
  {
    return;
  }
  // Quiet: views without HiddenRepresentations (spreadsheets) are left alone.
  vtkSMPropertyHelper hidden(target->getProxy(), "HiddenRepresentations", true);
  if (show)
  {
    hidden.Add(this->FalloffSphere);
  }
  else
  {
    hidden.Remove(this->FalloffSphere);
  }
  target->getProxy()->UpdateVTKObjects();
}

void pqFFDMoveHandlePropertyWidget::hideEvent(QHideEvent* event)
{
  // The base class records the handle as hidden, since deselect() hid it just before.
  const bool shown = this->isWidgetVisible();
  this->Superclass::hideEvent(event);
  this->VisibleState = shown;
}

void pqFFDMoveHandlePropertyWidget::updateWidgetVisibility()
{
  this->Superclass::updateWidgetVisibility();
  this->updateFalloffSphere();
}

void pqFFDMoveHandlePropertyWidget::updateFalloffSphere()
{
  vtkSMProxy* smproxy = this->proxy();
  double position[3];
  vtkSMUncheckedPropertyHelper(smproxy, "HandlePosition").Get(position, 3);
  const double radius = vtkSMUncheckedPropertyHelper(smproxy, "FalloffRadius").GetAsDouble();
  const bool show = radius > 0.0 && this->isSelected() && this->isWidgetVisible() && this->view();
  vtkSMPropertyHelper(this->FalloffSphere, "Center").Set(position, 3);
  vtkSMPropertyHelper(this->FalloffSphere, "Radius").Set(show ? radius : 1.0);
  vtkSMPropertyHelper(this->FalloffSphere, "Visibility").Set(show ? 1 : 0);
  this->FalloffSphere->UpdateVTKObjects();
  this->render();
}

void pqFFDMoveHandlePropertyWidget::placeAtChosenPoints()
{
  vtkSMProxy* smproxy = this->proxy();
  smproxy->UpdatePropertyInformation();
  if (vtkSMPropertyHelper(smproxy, "NumberOfChosenPoints").GetAsIdType() <= 0)
  {
    return;
  }
  double center[3], origin[3], position[3];
  vtkSMPropertyHelper(smproxy, "ChosenCenter").Get(center, 3);
  vtkSMPropertyHelper(smproxy, "HandleOrigin").Get(origin, 3);
  vtkSMPropertyHelper(smproxy, "HandlePosition").Get(position, 3);
  if (center[0] == origin[0] && center[1] == origin[1] && center[2] == origin[2])
  {
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    position[k] = center[k] + (position[k] - origin[k]);
  }
  BEGIN_UNDO_EXCLUDE();
  vtkSMPropertyHelper(smproxy, "HandleOrigin").Set(center, 3);
  vtkSMPropertyHelper(smproxy, "HandlePosition").Set(position, 3);
  smproxy->UpdateVTKObjects();
  END_UNDO_EXCLUDE();
  this->render();
}
