// What the tool tests share: acting as a user does (typing into a field, dragging
// with the left button held) and comparing results (models by their differences,
// curves bit for bit).
#pragma once

#include <QApplication>
#include <QLineEdit>
#include <QMouseEvent>
#include <QStringList>
#include <QVariant>
#include <QtTest>
#include <cstring>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/ModelCompare.h"

namespace reconsim::gui::testing {

// The differences compare_models finds, one per line (empty: equal models).
inline QString differences(const Model& a, const Model& b) {
  QStringList lines;
  for (const std::string& d : compare_models(a, b)) lines << QString::fromStdString(d);
  return lines.join('\n');
}

// Types `text` into a line edit as a user does, and presses Return.
inline void type(QLineEdit* edit, const QString& text) {
  edit->setFocus();
  edit->selectAll();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

// A mouse move with the left button held, sent straight to the widget
// (QTest::mouseMove only moves the cursor).
inline void dragTo(QWidget* widget, const QPoint& to) {
  QMouseEvent move(QEvent::MouseMove, to, widget->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
}

// A list of numbers a tool returned through a Q_INVOKABLE.
inline std::vector<double> toVector(const QVariant& list) {
  std::vector<double> v;
  for (const QVariant& value : list.toList()) v.push_back(value.toDouble());
  return v;
}

// Equal to the last bit (NaNs with the same payload included).
inline bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace reconsim::gui::testing
