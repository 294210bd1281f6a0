// Draws the GUI's toolbar icons (docs/gui.md "Toolbar icons") and writes, for each, the SVG
// resources/icons/actions/<name>.svg and the PNGs <name>-<16|24|32|48>.png the GUI compiles in. Both come
// from the one set of shapes below, so the SVG is the PNGs' exact source (Debian's Qt here has no QtSvg
// and there is no rsvg-convert or Inkscape to render an SVG). Run by scripts/render-icons.sh.
//
// Style: a 24 x 24 grid, 1.5 unit outlines with round caps and joins in the application icon's dark blue,
// light or coloured fills, so every shape has a dark edge (seen on light palettes) and a light or coloured
// body (seen on dark ones); the undo/redo/reset arrows are in a mid blue seen on both.
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QSaveFile>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

const QColor kInk("#1f3b5a");     // outlines: the application icon's blue
const QColor kPaper("#f4f6f9");   // document bodies
const QColor kArrow("#2f7dd1");   // undo, redo, reset view
const QColor kFolder("#e8b04b");  // open: the application icon's amber
const QColor kGreen("#2e9b5f");   // run, new
const QColor kAmber("#e0a526");   // pause
const QColor kRed("#d0493e");     // stop
const QColor kDisk("#4a7fc1");    // save
const QColor kCurve("#2e9b5f");   // the result curve

struct Shape {
  QPainterPath path;
  QColor fill;  // invalid: no fill
  QColor stroke;
  double width = 1.5;
};

struct Icon {
  const char* name;
  std::vector<Shape> shapes;
};

Shape filled(QPainterPath path, QColor fill, QColor stroke = kInk, double width = 1.5) {
  return {std::move(path), fill, stroke, width};
}
Shape stroked(QPainterPath path, QColor stroke, double width = 1.5) {
  return {std::move(path), QColor(), stroke, width};
}

QPainterPath polygon(std::initializer_list<QPointF> points, bool closed = true) {
  QPainterPath p;
  bool first = true;
  for (const QPointF& q : points) {
    if (first)
      p.moveTo(q);
    else
      p.lineTo(q);
    first = false;
  }
  if (closed) p.closeSubpath();
  return p;
}

// A sheet of paper with its top right corner folded.
QPainterPath document() {
  return polygon({{5, 2.5}, {14.5, 2.5}, {19, 7}, {19, 21.5}, {5, 21.5}});
}
QPainterPath documentFold() {
  return polygon({{14.5, 2.5}, {14.5, 7}, {19, 7}}, false);
}

// An arrow along a circular arc (centre c, radius r, from angle a0 to a1 in degrees, counter-clockwise
// positive as in QPainterPath::arcTo) ending in a head.
std::vector<Shape> arcArrow(QPointF c, double r, double a0, double span, QColor colour) {
  QPainterPath arc;
  const QRectF box(c.x() - r, c.y() - r, 2 * r, 2 * r);
  arc.arcMoveTo(box, a0);
  arc.arcTo(box, a0, span);
  const double a1 = (a0 + span) * M_PI / 180;
  const QPointF end(c.x() + r * std::cos(a1), c.y() - r * std::sin(a1));
  // Tangent of the arc at its end, in the direction of travel (screen y points down).
  const double sign = span > 0 ? 1 : -1;
  const QPointF t(-std::sin(a1) * sign, -std::cos(a1) * sign);
  const QPointF n(-t.y(), t.x());
  const double head = 4.2;
  QPainterPath tip = polygon({end + t * head * 0.9, end + n * head * 0.75, end - n * head * 0.75});
  return {stroked(arc, colour, 2.2), filled(tip, colour, colour, 1.0)};
}

std::vector<Icon> icons() {
  std::vector<Icon> all;

  Icon create{"new", {filled(document(), kPaper), stroked(documentFold(), kInk)}};
  QPainterPath plus = polygon({{12, 11}, {12, 19}}, false);
  plus.addPath(polygon({{8, 15}, {16, 15}}, false));
  create.shapes.push_back(stroked(plus, kGreen, 2.2));
  all.push_back(create);

  QPainterPath back = polygon({{2.5, 5.5}, {9, 5.5}, {11, 7.5}, {20, 7.5}, {20, 19.5}, {2.5, 19.5}});
  QPainterPath front = polygon({{2.5, 19.5}, {5.5, 11}, {22.5, 11}, {19.5, 19.5}});
  all.push_back({"open", {filled(back, kFolder.darker(115)), filled(front, kFolder)}});

  QPainterPath disk;
  disk.addRoundedRect(QRectF(3, 3, 18, 18), 2, 2);
  QPainterPath label;
  label.addRect(QRectF(6.5, 3, 11, 6.5));
  QPainterPath shutter;
  shutter.addRect(QRectF(7, 14, 10, 7));
  all.push_back({"save", {filled(disk, kDisk), filled(label, kPaper), filled(shutter, kPaper)}});

  all.push_back({"undo", arcArrow({13, 14}, 6.5, 10, 180, kArrow)});
  all.push_back({"redo", arcArrow({11, 14}, 6.5, 170, -180, kArrow)});

  all.push_back({"run", {filled(polygon({{6, 3.5}, {20, 12}, {6, 20.5}}), kGreen, kGreen.darker(160))}});
  QPainterPath bars;
  bars.addRoundedRect(QRectF(5.5, 4, 4.5, 16), 1, 1);
  bars.addRoundedRect(QRectF(14, 4, 4.5, 16), 1, 1);
  all.push_back({"pause", {filled(bars, kAmber, kAmber.darker(170))}});
  QPainterPath square;
  square.addRoundedRect(QRectF(5, 5, 14, 14), 1.5, 1.5);
  all.push_back({"stop", {filled(square, kRed, kRed.darker(170))}});

  // Reset view: a cube seen from a corner inside a turning arrow.
  Icon reset{"reset-view", arcArrow({12, 12}, 9, 120, 280, kArrow)};
  QPainterPath cube = polygon({{12, 7.5}, {16, 9.7}, {16, 14.3}, {12, 16.5}, {8, 14.3}, {8, 9.7}});
  QPainterPath edges = polygon({{8, 9.7}, {12, 11.9}, {16, 9.7}}, false);
  edges.addPath(polygon({{12, 11.9}, {12, 16.5}}, false));
  reset.shapes.push_back(filled(cube, kPaper, kInk, 1.2));
  reset.shapes.push_back(stroked(edges, kInk, 1.2));
  all.push_back(reset);

  // Open result: a chart sheet with a vibration curve.
  QPainterPath sheet;
  sheet.addRoundedRect(QRectF(2.5, 3.5, 19, 17), 1.5, 1.5);
  QPainterPath axes = polygon({{6, 6.5}, {6, 17}, {19, 17}}, false);
  QPainterPath curve(QPointF(6, 12));
  for (int i = 0; i < 4; ++i) {
    const double x = 6 + 3.25 * i;
    curve.quadTo(QPointF(x + 1.625, i % 2 ? 15.5 - 0.5 * i : 7.5 + 0.7 * i), QPointF(x + 3.25, 12));
  }
  all.push_back({"open-result", {filled(sheet, kPaper), stroked(axes, kInk, 1.2), stroked(curve, kCurve, 1.8)}});
  return all;
}

QString svgPath(const QPainterPath& path) {
  QString d;
  auto number = [](double v) { return QString::number(std::round(v * 1000) / 1000, 'g', 6); };
  for (int i = 0; i < path.elementCount(); ++i) {
    const auto e = path.elementAt(i);
    if (e.isMoveTo()) {
      d += QString("M%1 %2 ").arg(number(e.x), number(e.y));
    } else if (e.isLineTo()) {
      d += QString("L%1 %2 ").arg(number(e.x), number(e.y));
    } else if (e.isCurveTo()) {
      const auto c2 = path.elementAt(i + 1), end = path.elementAt(i + 2);
      d += QString("C%1 %2 %3 %4 %5 %6 ")
               .arg(number(e.x), number(e.y), number(c2.x), number(c2.y), number(end.x), number(end.y));
      i += 2;
    }
  }
  return d.trimmed();
}

bool writeSvg(const Icon& icon, const QString& file) {
  QString svg = QString(
                    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<!-- RailFlex toolbar icon \"%1\": generated by scripts/render_action_icons.cpp, edit there. -->\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"24\" height=\"24\" viewBox=\"0 0 24 24\">\n")
                    .arg(icon.name);
  for (const Shape& s : icon.shapes)
    svg += QString(
               "  <path d=\"%1\" fill=\"%2\" stroke=\"%3\" stroke-width=\"%4\" stroke-linecap=\"round\" "
               "stroke-linejoin=\"round\"/>\n")
               .arg(svgPath(s.path), s.fill.isValid() ? s.fill.name() : QString("none"), s.stroke.name())
               .arg(s.width);
  svg += "</svg>\n";
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly)) return false;
  out.write(svg.toUtf8());
  return out.commit();
}

QImage render(const Icon& icon, int size) {
  QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(size / 24.0, size / 24.0);
  for (const Shape& s : icon.shapes) {
    p.setPen(QPen(s.stroke, s.width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(s.fill.isValid() ? QBrush(s.fill) : Qt::NoBrush);
    p.drawPath(s.path);
  }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  QGuiApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_action_icons FOLDER\n");
    return 2;
  }
  const QString folder = argv[1];
  for (const Icon& icon : icons()) {
    const QString svg = QString("%1/%2.svg").arg(folder, icon.name);
    if (!writeSvg(icon, svg)) {
      std::fprintf(stderr, "cannot write %s\n", qPrintable(svg));
      return 1;
    }
    for (int size : {16, 24, 32, 48}) {
      const QString file = QString("%1/%2-%3.png").arg(folder, icon.name).arg(size);
      if (!render(icon, size).save(file)) {
        std::fprintf(stderr, "cannot write %s\n", qPrintable(file));
        return 1;
      }
    }
  }
  return 0;
}
