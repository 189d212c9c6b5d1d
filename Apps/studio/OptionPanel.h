// A form of one group of `pqmesh run`'s options (one stage's): a check box per flag, a list
// per option with a fixed set of values, a line edit for the rest. Its values are config
// entries (RunConfig.h), so the studio's session is what `pqmesh run --config` reads.
#pragma once

#include <CLI/CLI.hpp>

#include <QWidget>

#include <nlohmann/json.hpp>

#include <vector>

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace pqmesh
{
namespace studio
{

class OptionPanel : public QWidget
{
  Q_OBJECT

public:
  /// A form of `options` (their help texts become tool tips), filled with their defaults.
  OptionPanel(const std::vector<CLI::Option*>& options, QWidget* parent = nullptr);

  /// The options set to something other than their defaults, as config entries: `true` for
  /// flags, numbers where the option takes a number and the text is one, strings else. Options
  /// at their defaults are left out, so that they keep run's exact defaults (CLI11 prints
  /// them rounded).
  nlohmann::json Values() const;

  /// Sets the options `config` names; with `reset`, the others go back to their defaults.
  void SetValues(const nlohmann::json& config, bool reset);

  /// Whether the panel has the option of config key `key`.
  bool Has(const std::string& key) const;

  /// The line edit of a path option, to attach a file chooser (null for other options).
  QLineEdit* LineEdit(const std::string& key) const;

signals:
  /// Any value changed by the user.
  void Changed();

private:
  struct Field
  {
    std::string Key;
    std::string Type;    ///< CLI11's type name ("FLOAT", "INT", "TEXT:{jet,face,ii}")
    std::string Default; ///< as a line edit shows it
    int Expected = 1;
    QCheckBox* Flag = nullptr;
    QComboBox* Choice = nullptr;
    QLineEdit* Text = nullptr;
  };
  std::vector<Field> Fields;
};

} // namespace studio
} // namespace pqmesh
