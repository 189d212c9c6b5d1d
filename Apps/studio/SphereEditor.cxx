#include "SphereEditor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include <sstream>
#include <vector>

namespace pqmesh
{
namespace studio
{

namespace
{

// The representations, as SPEC prefixes, with the number of numeric parameters each takes
// (-1: a file).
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

std::string Number(double value)
{
  std::ostringstream out;
  out.precision(10); // the spin boxes' 6 decimals, at any magnitude
  out << value;
  return out.str();
}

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
    Values[3]->setValue(4); // a box with rounded corners, the thesis' example
  }
  File->setEnabled(parameters < 0);
  Browse->setEnabled(parameters < 0);
}

std::string SphereEditor::Spec() const
{
  const auto& representation = kRepresentations[Representation->currentIndex()];
  std::string spec = representation.Name;
  if (representation.Parameters < 0)
  {
    return spec + ":" + File->text().trimmed().toStdString();
  }
  for (int i = 0; i < representation.Parameters; ++i)
  {
    spec += (i == 0 ? ":" : ",") + Number(Values[i]->value());
  }
  return spec == "sphere:1" ? "sphere" : spec;
}

bool SphereEditor::SetSpec(const std::string& spec)
{
  const std::size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  for (int r = 0; r < static_cast<int>(std::size(kRepresentations)); ++r)
  {
    const auto& representation = kRepresentations[r];
    if (name != representation.Name)
    {
      continue;
    }
    std::vector<double> numbers;
    if (representation.Parameters > 0)
    {
      std::stringstream in(rest);
      std::string item;
      while (std::getline(in, item, ','))
      {
        try
        {
          numbers.push_back(std::stod(item));
        }
        catch (const std::exception&)
        {
          return false;
        }
      }
      if (name == "sphere" && numbers.empty())
      {
        numbers.push_back(1.0);
      }
      if (static_cast<int>(numbers.size()) != representation.Parameters)
      {
        return false;
      }
    }
    const QSignalBlocker quiet(this);
    const QSignalBlocker quietList(Representation);
    Representation->setCurrentIndex(r);
    ShowFields();
    for (std::size_t i = 0; i < numbers.size(); ++i)
    {
      const QSignalBlocker quietValue(Values[i]);
      Values[i]->setValue(numbers[i]);
    }
    if (representation.Parameters < 0)
    {
      File->setText(QString::fromStdString(rest));
    }
    return true;
  }
  return false;
}

} // namespace studio
} // namespace pqmesh
