// The relative sphere R as a form: its representation (sphere, ellipsoid, superellipsoid,
// spherical-harmonic file, convex mesh file) and that representation's parameters. It writes
// and reads `--sphere`'s SPEC (relative.md), the text pqmesh run and the session keep.
#pragma once

#include <QWidget>

#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;

namespace pqmesh
{
namespace studio
{

class SphereEditor : public QWidget
{
  Q_OBJECT

public:
  explicit SphereEditor(QWidget* parent = nullptr);

  /// The SPEC the form describes ("ellipsoid:1,1,0.7").
  std::string Spec() const;
  /// Shows `spec` in the form; a SPEC it cannot show (malformed: pqmesh run reports it when
  /// applied) leaves the form as it is and returns false.
  bool SetSpec(const std::string& spec);

signals:
  /// The user changed R: Spec() has the new SPEC.
  void Changed();

private:
  void ShowFields();

  QComboBox* Representation = nullptr;
  QDoubleSpinBox* Values[4] = { nullptr, nullptr, nullptr, nullptr };
  QLineEdit* File = nullptr;
  QPushButton* Browse = nullptr;
};

} // namespace studio
} // namespace pqmesh
