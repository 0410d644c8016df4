// SPDX-License-Identifier: MIT
// The paper's block figure: the map cut into blocks, each labelled with its 1-based id (blue) and
// its value (red). Local minima are outlined in red, impassable blocks greyed, the goal's block
// outlined dash-dotted; at a trace step the raised block and its neighbours are outlined. The
// path, the descent and the markers lie under the haloed values; the legend wraps to the width.
#pragma once

#include <QWidget>
#include <vector>

#include "widgets/fieldview/fill_scene.h"
#include "widgets/common/retranslator.h"

namespace bd {

class BlockView : public QWidget {
  Q_OBJECT

 public:
  explicit BlockView(QWidget* parent = nullptr);

  void setBlockLayout(const BlockLayout& layout);
  const BlockLayout& blockLayout() const { return m_layout; }
  // The values shown (index id - 1); local minima are recomputed from them.
  void setValues(const std::vector<double>& values);
  const std::vector<double>& values() const { return m_values; }
  // Outline `block` (raised at the current step; 0 = none) and `neighbours`.
  void setHighlight(int block, const std::vector<int>& neighbours);
  // The outlined block is the descent's next one (a path-construction step), not a raised one:
  // the legend says so.
  void setHighlightIsDescent(bool descent) {
    m_highlightIsDescent = descent;
    update();
  }
  int highlightedBlock() const { return m_highlight; }
  const std::vector<int>& highlightedNeighbours() const { return m_neighbours; }
  const std::vector<int>& localMinima() const { return m_minima; }
  // Passable nodes with no route to the goal (FillResult::unreachable): the fill cannot raise
  // them, so they are hatched as pockets instead of outlined as minima (#26: on the warehouse
  // the red outlines stayed after the fill).
  void setUnreachable(const std::vector<int>& nodes);
  const std::vector<int>& unreachable() const { return m_unreachable; }
  // The minima outlined in red: localMinima() without the unreachable pockets.
  std::vector<int> outlinedMinima() const;
  // The block-level descent plain APF would take from `block` (0 = none shown) over the values
  // shown: drawn as a line, ending in a red cross where it is trapped.
  void setDescentStart(int block);
  const std::vector<int>& descent() const { return m_descent; }
  bool descentTrapped() const;
  // "Descent from block 5: trapped in block 55 after 3 steps" (empty without a start).
  QString descentText() const;

  // The start and goal (map pixels; negative = none) and the planned path, drawn as in every view.
  void setMarkers(Point2 start, Point2 goal, const Path& path);
  const Path& path() const { return m_path; }

  // Where block `id` is drawn, and which block (which node: a cut block's part) is under a widget
  // position (0 = none).
  QRectF blockRect(int id) const;
  int blockAtPosition(QPointF position) const;
  int nodeAtPosition(QPointF position) const;
  // Node `id`'s value, its neighbours with theirs, and why it is or is not a local minimum (the
  // fill's definition: passable, not the goal's, no strictly lower enterable neighbour): the
  // tooltip's and a click's text.
  QString explanation(int id) const;
  // The node clicked last (its neighbours outlined) and its explanation; 0 / empty = none.
  int selectedNode() const { return m_selected; }
  QString selectedText() const { return m_selected ? explanation(m_selected) : QString(); }

  // Writes the figure to `file` (PNG, SVG or PDF by extension, vectors kept); the problem, or
  // empty on success.
  QString exportFigure(const QString& file);

  // The legend's entries as drawn now (for tests).
  QStringList legendTexts() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void blockClicked(int id);
  // A click explained node `id` (the text of explanation(id)).
  void blockExplained(int id, const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  bool event(QEvent* event) override;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  QRectF gridArea() const;
  double cellSize() const;
  QColor fillFor(int id) const;
  QPointF toWidget(Point2 p) const;  // a map pixel point, where it is drawn
  void paintBlocks(QPainter& p, double cell) const;
  void paintLines(QPainter& p, double cell) const;
  void paintLabels(QPainter& p, double cell) const;
  void paintOutlines(QPainter& p, double cell) const;
  void paintLegend(QPainter& p) const;
  struct LegendEntry {
    enum class Kind { Text, Outline, Filled, Hatched, Line } kind;
    QColor colour;
    Qt::PenStyle style;
    QString text;
  };
  std::vector<LegendEntry> legendEntries() const;
  std::vector<QPointF> legendLayout(double width, double* height) const;
  double legendHeight() const;
  QFont legendFont() const;
  struct LegendKey {
    int width = -1;
    bool noDescent = false, path = false, noPockets = false, descentHighlight = false;
    int generation = 0;
    bool operator==(const LegendKey&) const = default;
  };
  mutable LegendKey m_legendKey;
  mutable double m_legendHeight = 0.0;
  int m_legendGeneration = 0;
  static QColor pathInk();
  static QColor descentInk();

  BlockLayout m_layout;
  std::vector<double> m_values;
  std::vector<int> m_minima;
  std::vector<int> m_unreachable;  // ascending
  int m_highlight = 0;
  bool m_highlightIsDescent = false;
  std::vector<int> m_neighbours;
  int m_descentStart = 0;
  std::vector<int> m_descent;
  int m_selected = 0;
  Point2 m_start{-1.0, -1.0};
  Point2 m_goal{-1.0, -1.0};
  Path m_path;
  double m_low = 0.0;  // the colour range of the passable blocks
  double m_high = 1.0;
};

}  // namespace bd
