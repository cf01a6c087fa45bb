#include "widgets/FigureExporter.h"

#include <cmath>
#include <stdexcept>

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>
#include <QFileInfo>
#include <QImage>
#include <QMarginsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "widgets/Palette.h"

namespace dm {

namespace {

constexpr double kMmPerInch = 25.4;

void requirePlot(const QwtPlot* plot) {
  if (plot == nullptr) throw std::invalid_argument("FigureExporter::renderTo: null plot");
}

}  // namespace

std::optional<FigureExporter::Format> FigureExporter::formatFor(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("png")) return Format::Png;
  if (suffix == QLatin1String("svg")) return Format::Svg;
  if (suffix == QLatin1String("pdf")) return Format::Pdf;
  return std::nullopt;
}

FigureExporter::Status FigureExporter::renderTo(QwtPlot* plot, const QString& path, const QSizeF& sizeMM, int dpi) {
  requirePlot(plot);
  if (!(sizeMM.width() > 0.0) || !(sizeMM.height() > 0.0) || !std::isfinite(sizeMM.width()) ||
      !std::isfinite(sizeMM.height()) || dpi < kMinDpi || dpi > kMaxDpi)
    return Status::InvalidSize;
  const double w = sizeMM.width() / kMmPerInch * dpi;
  const double h = sizeMM.height() / kMmPerInch * dpi;
  if (w > kMaxPixels || h > kMaxPixels) return Status::InvalidSize;
  const QSize pixels(static_cast<int>(std::lround(w)), static_cast<int>(std::lround(h)));
  return render(plot, path, pixels, sizeMM, dpi);
}

FigureExporter::Status FigureExporter::renderTo(QwtPlot* plot, const QString& path, const QSize& pixels, int dpi) {
  requirePlot(plot);
  if (dpi < kMinDpi || dpi > kMaxDpi) return Status::InvalidSize;
  const QSizeF sizeMM(pixels.width() * kMmPerInch / dpi, pixels.height() * kMmPerInch / dpi);
  return render(plot, path, pixels, sizeMM, dpi);
}

FigureExporter::Status FigureExporter::render(QwtPlot* plot, const QString& path, const QSize& pixels,
                                              const QSizeF& sizeMM, int dpi) {
  const std::optional<Format> format = formatFor(path);
  if (!format) return Status::UnsupportedFormat;
  if (pixels.width() < 1 || pixels.height() < 1 || pixels.width() > kMaxPixels || pixels.height() > kMaxPixels)
    return Status::InvalidSize;

  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return Status::WriteFailed;

  QwtPlotRenderer renderer;
  // A figure gets a white page, not the window colour of the current style.
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  const QRectF pageRect(0.0, 0.0, pixels.width(), pixels.height());

  switch (*format) {
    case Format::Png: {
      QImage image(pixels, QImage::Format_ARGB32);
      // Point-size fonts follow the image resolution.
      const int dotsPerMeter = static_cast<int>(std::lround(dpi / kMmPerInch * 1000.0));
      image.setDotsPerMeterX(dotsPerMeter);
      image.setDotsPerMeterY(dotsPerMeter);
      image.fill(palette::kCanvas);
      QPainter painter(&image);
      renderer.render(plot, &painter, pageRect);
      painter.end();
      if (!image.save(&file, "PNG")) return Status::WriteFailed;
      break;
    }
    case Format::Svg: {
      QSvgGenerator generator;
      generator.setOutputDevice(&file);
      generator.setSize(pixels);
      generator.setViewBox(pageRect);
      generator.setResolution(dpi);
      generator.setTitle(plot->title().text());
      generator.setDescription(QStringLiteral("DeltaMatch figure"));
      QPainter painter;
      if (!painter.begin(&generator)) return Status::WriteFailed;
      renderer.render(plot, &painter, pageRect);
      painter.end();
      break;
    }
    case Format::Pdf: {
      QPdfWriter writer(&file);
      writer.setCreator(QStringLiteral("DeltaMatch"));
      writer.setTitle(plot->title().text());
      writer.setResolution(dpi);
      writer.setPageLayout(QPageLayout(QPageSize(sizeMM, QPageSize::Millimeter, QString(), QPageSize::ExactMatch),
                                       QPageLayout::Portrait, QMarginsF(0.0, 0.0, 0.0, 0.0)));
      QPainter painter;
      if (!painter.begin(&writer)) return Status::WriteFailed;
      renderer.render(plot, &painter, pageRect);
      painter.end();
      break;
    }
  }
  if (file.error() != QFileDevice::NoError || !file.commit()) return Status::WriteFailed;
  return Status::Ok;
}

QString FigureExporter::statusText(Status status) {
  switch (status) {
    case Status::Ok:
      return QStringLiteral("exported");
    case Status::UnsupportedFormat:
      return QStringLiteral("unsupported file type (use .png, .svg or .pdf)");
    case Status::InvalidSize:
      return QStringLiteral("invalid figure size or resolution");
    case Status::WriteFailed:
      return QStringLiteral("the file could not be written");
  }
  return QString();
}

}  // namespace dm
