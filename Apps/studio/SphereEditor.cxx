#include "SphereEditor.h"

#include "vtkPQRelativeSphere.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include <vtkNew.h>

#include <string>

namespace pqmesh
{
namespace studio
{

namespace
{

// The representations in vtkPQRelativeSphere's order, as SPEC prefixes, with the number of
// numeric parameters each takes (-1: a file).
struct Representation
{
  const char* Name;
  const char* Title;
  int Parameters;
};
constexpr Representation kRepresentations[] = {
  { "sphere", "sphere (classical curvature)", 1 },
  { "ellipsoid", "ellipsoid A, B, C", 3 },
  { "superellipsoid", "superellipsoid A, B, C, exponent", 4 },
  { "sh", "spherical harmonics (JSON file)", -1 },
  { "mesh", "convex mesh (file)", -1 },
};
static_assert(vtkPQRelativeSphere::SUPERELLIPSOID == 2 &&
                vtkPQRelativeSphere::SPHERICAL_HARMONICS == 3 && vtkPQRelativeSphere::MESH == 4,
  "kRepresentations follows vtkPQRelativeSphere's order");

} // namespace

SphereEditor::SphereEditor(QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  Representation = new QComboBox(this);
  for (const auto& representation : kRepresentations)
  {
    Representation->addItem(representation.Title, representation.Name);
  }
  Representation->setToolTip("R's representation (relative.md); the SPEC field below follows");
  form->addRow("R", Representation);
  auto* values = new QHBoxLayout();
  for (QDoubleSpinBox*& value : Values)
  {
    value = new QDoubleSpinBox(this);
    value->setDecimals(6);
    value->setRange(1e-4, 1e4);
    value->setSingleStep(0.05);
    value->setValue(1.0);
    value->setKeyboardTracking(false); // Changed once a value is entered, not per digit
    values->addWidget(value);
    connect(
      value, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &SphereEditor::Changed);
  }
  form->addRow("parameters", values);
  auto* file = new QHBoxLayout();
  File = new QLineEdit(this);
  Browse = new QPushButton("...", this);
  file->addWidget(File, 1);
  file->addWidget(Browse);
  form->addRow("file", file);
  connect(File, &QLineEdit::editingFinished, this, &SphereEditor::Changed);
  connect(Browse, &QPushButton::clicked, this,
    [this]
    {
      const bool sh = Representation->currentData().toString() == "sh";
      const QString path = QFileDialog::getOpenFileName(this,
        sh ? "Spherical-harmonic coefficients" : "A closed convex mesh", QString(),
        sh ? "JSON (*.json)" : "Meshes (*.vtp *.vtk *.obj *.ply *.stl *.off)");
      if (!path.isEmpty())
      {
        File->setText(path);
        emit Changed();
      }
    });
  connect(Representation, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    [this]
    {
      ShowFields();
      emit Changed();
    });
  ShowFields();
}

void SphereEditor::ShowFields()
{
  const int parameters = kRepresentations[Representation->currentIndex()].Parameters;
  for (int i = 0; i < 4; ++i)
  {
    Values[i]->setVisible(i < parameters);
  }
  // The superellipsoid's exponent is a power (2: the ellipsoid), not a length.
  const QSignalBlocker quiet(Values[3]);
  Values[3]->setRange(parameters == 4 ? 1.01 : 1e-4, parameters == 4 ? 100 : 1e4);
  if (parameters == 4 && Values[3]->value() < 1.5)
  {
    vtkNew<vtkPQRelativeSphere> defaults; // the thesis' architectural example
    Values[3]->setValue(defaults->GetExponent());
  }
  File->setEnabled(parameters < 0);
  Browse->setEnabled(parameters < 0);
}

std::string SphereEditor::Spec() const
{
  // vtkPQRelativeSphere owns the SPEC grammar: the editor's R, spelled by it.
  const auto& representation = kRepresentations[Representation->currentIndex()];
  vtkNew<vtkPQRelativeSphere> sphere;
  if (representation.Parameters < 0)
  {
    const std::string file = File->text().trimmed().toStdString();
    return sphere->SetFromSpec(std::string(representation.Name) + ":" + file, false) ==
               vtkPQRelativeSphere::SUCCESS
             ? sphere->GetSpec()
             : std::string(representation.Name) + ":";
  }
  sphere->SetRepresentation(Representation->currentIndex());
  sphere->SetRadius(Values[0]->value());
  sphere->SetAxes(Values[0]->value(), Values[1]->value(), Values[2]->value());
  sphere->SetExponent(Values[3]->value());
  return sphere->GetSpec();
}

bool SphereEditor::SetSpec(const std::string& spec)
{
  vtkNew<vtkPQRelativeSphere> sphere;
  if (sphere->SetFromSpec(spec, false) != vtkPQRelativeSphere::SUCCESS)
  {
    return false;
  }
  const int r = sphere->GetRepresentation();
  const QSignalBlocker quiet(this);
  const QSignalBlocker quietList(Representation);
  Representation->setCurrentIndex(r);
  ShowFields();
  const double* axes = sphere->GetAxes();
  const double numbers[4] = { r == vtkPQRelativeSphere::SPHERE ? sphere->GetRadius() : axes[0],
    axes[1], axes[2], sphere->GetExponent() };
  for (int i = 0; i < kRepresentations[r].Parameters; ++i)
  {
    const QSignalBlocker quietValue(Values[i]);
    Values[i]->setValue(numbers[i]);
  }
  if (kRepresentations[r].Parameters < 0)
  {
    File->setText(QString::fromStdString(sphere->GetSpecFileName()));
  }
  return true;
}

} // namespace studio
} // namespace pqmesh
