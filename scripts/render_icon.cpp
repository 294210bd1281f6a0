// Renders resources/icons/railflex-<size>.png from the same shapes as resources/icons/railflex.svg (the
// Debian build has no SVG renderer for ImageMagick or Qt's image plugins). Run by scripts/render-icons.sh.
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <cstdio>

int main(int argc, char** argv) {
  QGuiApplication app(argc, argv);
  if (argc < 2) return 2;
  const QString folder = argv[1];
  for (int size : {16, 32, 48, 64, 128, 256}) {
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 256.0, size / 256.0);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor("#1f3b5a"));
    p.drawRoundedRect(QRectF(8, 8, 240, 240), 40, 40);
    p.setBrush(QColor("#c8ced6"));
    p.drawRoundedRect(QRectF(24, 196, 208, 14), 3, 3);
    p.setBrush(QColor("#8d96a1"));
    p.drawRect(QRectF(112, 210, 32, 22));
    QPainterPath axle(QPointF(52, 118));
    axle.quadTo(QPointF(128, 150), QPointF(204, 118));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor("#e8b04b"), 14, Qt::SolidLine, Qt::RoundCap));
    p.drawPath(axle);
    for (double cx : {52.0, 204.0}) {
      p.setPen(QPen(QColor("#0f2236"), 6));
      p.setBrush(QColor("#dfe5ec"));
      p.drawEllipse(QPointF(cx, 128), 22, 68);
      p.setPen(Qt::NoPen);
      p.setBrush(QColor("#0f2236"));
      p.drawEllipse(QPointF(cx, 128), 8, 24);
    }
    QPainterPath wave(QPointF(84, 64));
    for (int i = 0; i < 4; ++i) {
      const double x = 84 + 22 * i;
      wave.quadTo(QPointF(x + 11, i % 2 ? 80 : 48), QPointF(x + 22, 64));
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor("#6fd0a8"), 7, Qt::SolidLine, Qt::RoundCap));
    p.drawPath(wave);
    p.end();
    const QString file = QString("%1/railflex-%2.png").arg(folder).arg(size);
    if (!image.save(file)) {
      std::fprintf(stderr, "cannot write %s\n", qPrintable(file));
      return 1;
    }
  }
  return 0;
}
