#include "SceneRender.h"

#include "render/MeshRenderer.h"

#include <QPainter>
#include <QStringList>

#include <cstring>

namespace btview {

namespace {
Eigen::Vector4f rgba(const QColor &c) {
  return {static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
          static_cast<float>(c.blueF()), static_cast<float>(c.alphaF())};
}

/// An image of the background alone (no surface is visible).
QImage filled(int width, int height, const QColor &background) {
  QImage out(width, height, QImage::Format_RGBA8888);
  out.fill(background);
  return out;
}

GpuFrame gpuFrame(const btv::RenderedImage &image) {
  return GpuFrame{image.texture, image.fence, image.width, image.height, image.refined};
}
} // namespace

btv::RenderOptions SceneRender::options(const ViewConfig &config, int width, int height,
                                        const QColor &background) {
  btv::RenderOptions o;
  o.width = width;
  o.height = height;
  config.applyTo(o);
  o.background = rgba(background);
  return o;
}

btv::Result<QImage> SceneRender::render(btv::FrameRenderer &renderer, const btv::Camera &camera,
                                        const ViewConfig &config, int width, int height,
                                        const QColor &background,
                                        std::vector<std::size_t> *survivors,
                                        const btv::PixelRect &tile, const btv::CancelToken *cancel,
                                        int pass) {
  btv::RenderOptions o = options(config, width, height, background);
  o.tile = tile;
  o.pass = pass;
  if (survivors)
    survivors->clear();
  if (o.surfaces.empty()) {
    return filled(tile.empty() ? width : tile.width, tile.empty() ? height : tile.height,
                  background);
  }
  auto img = renderer.render(camera, o, cancel);
  if (!img)
    return img.error();
  if (survivors)
    *survivors = img->survivors;
  return toImage(img.value());
}

btv::Result<GpuFrame> SceneRender::renderCpuToTexture(const btv::CpuRayCaster &caster,
                                                      const btv::Camera &camera,
                                                      const ViewConfig &config, int width,
                                                      int height, const QColor &background,
                                                      std::vector<std::size_t> *survivors,
                                                      const Refinement *refine) {
  btv::RenderOptions o = options(config, width, height, background);
  if (refine && refine->onPartial) {
    o.onRefine = [refine](btv::RenderedImage &&partial) {
      btv::frameTextureFromImage(partial);
      return refine->onPartial(gpuFrame(partial));
    };
    o.refineEveryMs = refine->everyMs;
  }
  if (survivors)
    survivors->clear();
  if (o.surfaces.empty())
    return GpuFrame{0, nullptr, width, height};
  auto img = caster.render(camera, o);
  if (!img)
    return img.error();
  if (survivors)
    *survivors = img->survivors;
  if (img->refined < 1.0)
    return gpuFrame(img.value()); // stopped: no pixels
  btv::frameTextureFromImage(img.value());
  return gpuFrame(img.value());
}

btv::Result<GpuFrame> SceneRender::renderToTexture(btv::Renderer &renderer,
                                                   const btv::Camera &camera,
                                                   const ViewConfig &config, int width, int height,
                                                   const QColor &background,
                                                   std::vector<std::size_t> *survivors,
                                                   const Refinement *refine) {
  btv::RenderOptions o = options(config, width, height, background);
  o.toTexture = true;
  if (refine && refine->onPartial) {
    o.onRefine = [refine](btv::RenderedImage &&partial) {
      return refine->onPartial(gpuFrame(partial));
    };
    o.underlay = refine->underlay;
    o.refineEveryMs = refine->everyMs;
    o.refineFirstChunk = refine->firstChunk;
  }
  if (refine) {
    o.pass = refine->pass;
    o.continueFrame = refine->continueFrame;
    o.partialVolume = refine->partialVolume;
    if (refine->partialVolume)
      o.underlay = refine->underlay;
  }
  if (survivors)
    survivors->clear();
  if (o.surfaces.empty())
    return GpuFrame{0, nullptr, width, height};
  auto img = renderer.render(camera, o);
  if (!img)
    return img.error();
  if (survivors)
    *survivors = img->survivors;
  return gpuFrame(img.value());
}

btv::Result<QImage> SceneRender::renderTiled(btv::FrameRenderer &renderer,
                                             const btv::Camera &camera, const ViewConfig &config,
                                             int width, int height, const QColor &background,
                                             int maxTile, std::vector<std::size_t> *survivors,
                                             const btv::ProgressSink &progress, int pass) {
  const int tile = std::max(64, maxTile);
  if (width <= tile && height <= tile)
    return render(renderer, camera, config, width, height, background, survivors, {},
                  progress.cancel, pass);
  QImage out(width, height, QImage::Format_RGBA8888);
  QPainter painter(&out);
  painter.setCompositionMode(QPainter::CompositionMode_Source);
  const int cols = (width + tile - 1) / tile, rows = (height + tile - 1) / tile;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (progress.cancelled())
        return btv::makeError(kCancelled);
      const btv::PixelRect t{c * tile, r * tile, std::min(tile, width - c * tile),
                             std::min(tile, height - r * tile)};
      auto part = render(renderer, camera, config, width, height, background, survivors, t,
                         progress.cancel, pass);
      if (!part)
        return part.error();
      painter.drawImage(t.x, t.y, part.value());
      progress.report(static_cast<double>(r * cols + c + 1) / (rows * cols));
    }
  painter.end();
  return out;
}

btv::Result<QImage> SceneRender::renderMesh(btv::MeshRenderer &meshes, const btv::BTVolume &volume,
                                            const btv::Camera &camera, const ViewConfig &config,
                                            int width, int height, const QColor &background) {
  const std::vector<btv::IsoSurface> surfaces = config.renderSurfaces();
  if (surfaces.empty()) {
    return filled(width, height, background);
  }
  auto image = meshes.render(btv::viewMatrices(camera, volume, width, height),
                             volume.latticeOffset().cast<float>(), surfaces, width, height,
                             rgba(background), config.phong, false,
                             config.clipping.latticeHalfSpaces(btv::latticeToPatient(volume)));
  if (!image)
    return image.error();
  return toImage(image.value());
}

btv::Result<GpuFrame> SceneRender::renderMeshToTexture(btv::MeshRenderer &meshes,
                                                       const btv::BTVolume &volume,
                                                       const btv::Camera &camera,
                                                       const ViewConfig &config, int width,
                                                       int height, const QColor &background) {
  const std::vector<btv::IsoSurface> surfaces = config.renderSurfaces();
  if (surfaces.empty())
    return GpuFrame{0, nullptr, width, height};
  auto image = meshes.render(btv::viewMatrices(camera, volume, width, height),
                             volume.latticeOffset().cast<float>(), surfaces, width, height,
                             rgba(background), config.phong, true,
                             config.clipping.latticeHalfSpaces(btv::latticeToPatient(volume)));
  if (!image)
    return image.error();
  return gpuFrame(image.value());
}

QImage SceneRender::toImage(const btv::RenderedImage &image) {
  return toImage(image.width, image.height, image.rgba);
}

QImage SceneRender::toImage(int width, int height, const std::vector<std::uint8_t> &rgba) {
  QImage out(width, height, QImage::Format_RGBA8888);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(out.scanLine(y), rgba.data() + row * static_cast<std::size_t>(y), row);
  return out;
}

void SceneRender::setMetadata(QImage &image, const std::map<QString, QString> &text) {
  for (const auto &[k, v] : text)
    image.setText(k, v);
}

} // namespace btview
