#include "OptionPanel.h"

#include "RunConfig.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLineEdit>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pqmesh
{
namespace studio
{

namespace
{

/// The values of a "TEXT:{a,b,c}" type name, empty for other types.
std::vector<std::string> Choices(const std::string& type)
{
  const std::size_t open = type.find('{');
  const std::size_t close = type.rfind('}');
  std::vector<std::string> choices;
  if (open == std::string::npos || close == std::string::npos || close < open)
  {
    return choices;
  }
  std::stringstream list(type.substr(open + 1, close - open - 1));
  std::string choice;
  while (std::getline(list, choice, ','))
  {
    choices.push_back(choice);
  }
  return choices;
}

bool IsNumeric(const std::string& type)
{
  return type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
}

/// CLI11 writes the default of an option of several values as "[1200,900]".
std::string Unbracketed(std::string text)
{
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']')
  {
    text = text.substr(1, text.size() - 2);
  }
  return text;
}

/// `text` as a JSON number when all of it is one, else as a string.
nlohmann::json Typed(const std::string& text, bool numeric)
{
  if (numeric)
  {
    try
    {
      std::size_t used = 0;
      const double value = std::stod(text, &used);
      // Integers as integers (2^53 and below are exact); nan and inf stay text for CLI11.
      if (used == text.size() && std::isfinite(value))
      {
        return text.find_first_of(".eE") == std::string::npos &&
                   std::abs(value) <= 9007199254740992.0
                 ? nlohmann::json(static_cast<long long>(value))
                 : nlohmann::json(value);
      }
    }
    catch (const std::exception&)
    {
    }
  }
  return text;
}

std::string Spelled(const nlohmann::json& value)
{
  if (value.is_string())
  {
    return value.get<std::string>();
  }
  if (value.is_array())
  {
    std::string text;
    for (const nlohmann::json& item : value)
    {
      text += (text.empty() ? "" : ",") + Spelled(item);
    }
    return text;
  }
  return value.dump();
}

} // namespace

OptionPanel::OptionPanel(const std::vector<CLI::Option*>& options, QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  for (CLI::Option* option : options)
  {
    Field field;
    field.Key = cli::RunConfigKey(option);
    field.Type = option->get_type_name();
    field.Expected = option->get_expected_max();
    const QString tip = QString::fromStdString(option->get_description());
    const std::string fallback = Unbracketed(option->get_default_str());
    field.Default = fallback;
    QWidget* widget = nullptr;
    if (option->get_expected_min() == 0)
    {
      field.Flag = new QCheckBox(this);
      connect(field.Flag, &QCheckBox::toggled, this, &OptionPanel::Changed);
      widget = field.Flag;
    }
    else if (const std::vector<std::string> choices = Choices(field.Type); !choices.empty())
    {
      field.Choice = new QComboBox(this);
      for (const std::string& choice : choices)
      {
        field.Choice->addItem(QString::fromStdString(choice));
      }
      field.Choice->setCurrentText(QString::fromStdString(fallback));
      connect(field.Choice, &QComboBox::currentTextChanged, this, &OptionPanel::Changed);
      widget = field.Choice;
    }
    else
    {
      field.Text = new QLineEdit(QString::fromStdString(fallback), this);
      field.Text->setPlaceholderText(QString::fromStdString(field.Type));
      connect(field.Text, &QLineEdit::editingFinished, this, &OptionPanel::Changed);
      widget = field.Text;
    }
    widget->setToolTip(tip);
    widget->setObjectName(QString::fromStdString(field.Key));
    form->addRow(QString::fromStdString(field.Key), widget);
    Fields.push_back(field);
  }
}

nlohmann::json OptionPanel::Values() const
{
  nlohmann::json values = nlohmann::json::object();
  for (const Field& field : Fields)
  {
    if (field.Flag)
    {
      if (field.Flag->isChecked())
      {
        values[field.Key] = true;
      }
      continue;
    }
    const std::string text =
      (field.Choice ? field.Choice->currentText() : field.Text->text()).trimmed().toStdString();
    if (text.empty() || text == field.Default)
    {
      continue;
    }
    const bool numeric = IsNumeric(field.Type);
    if (field.Expected > 1)
    {
      nlohmann::json list = nlohmann::json::array();
      std::stringstream items(text);
      std::string item;
      while (std::getline(items, item, ','))
      {
        list.push_back(Typed(item, numeric));
      }
      values[field.Key] = list;
    }
    else
    {
      values[field.Key] = Typed(text, numeric);
    }
  }
  return values;
}

void OptionPanel::SetValues(const nlohmann::json& config, bool reset)
{
  const QSignalBlocker quiet(this); // the caller applies once, not once per field
  for (Field& field : Fields)
  {
    const auto value = config.find(field.Key);
    if (value == config.end() && !reset)
    {
      continue;
    }
    const bool given = value != config.end();
    if (field.Flag)
    {
      const QSignalBlocker quietFlag(field.Flag);
      field.Flag->setChecked(given && value->is_boolean() && value->get<bool>());
    }
    else if (field.Choice)
    {
      const QSignalBlocker quietChoice(field.Choice);
      field.Choice->setCurrentText(QString::fromStdString(given ? Spelled(*value) : field.Default));
    }
    else
    {
      field.Text->setText(QString::fromStdString(given ? Spelled(*value) : field.Default));
    }
  }
}

bool OptionPanel::Has(const std::string& key) const
{
  return std::any_of(
    Fields.begin(), Fields.end(), [&key](const Field& field) { return field.Key == key; });
}

QLineEdit* OptionPanel::LineEdit(const std::string& key) const
{
  for (const Field& field : Fields)
  {
    if (field.Key == key)
    {
      return field.Text;
    }
  }
  return nullptr;
}

} // namespace studio
} // namespace pqmesh
