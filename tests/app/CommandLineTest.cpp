#include "CommandLineTest.h"

#include "CommandLine.h"

#include <QColor>
#include <QTest>

namespace btview {

void CommandLineTest::guiArguments() {
  const CommandLine c = CommandLine::parse(
      {QStringLiteral("scan.nhdr"), QStringLiteral("--filter"), QStringLiteral("catmull-rom"),
       QStringLiteral("--iso"), QStringLiteral("500:skin:0.3"), QStringLiteral("1150")});
  QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
  QVERIFY(!c.batch());
  QCOMPARE(c.path, QStringLiteral("scan.nhdr"));
  QVERIFY(c.filter.has_value());
  QVERIFY(c.filter->filter == btv::FilterKind::CatmullRom);
  QVERIFY(c.filter->partition == btv::PartitionKind::FaceCentered); // the default
  QCOMPARE(c.surfaces.size(), std::size_t{2});
  QCOMPARE(c.surfaces[0].value, 500.0f);
  QCOMPARE(c.surfaces[0].opacity, 0.3f);
  QCOMPARE(c.surfaces[1].value, 1150.0f);
  QCOMPARE(c.surfaces[1].opacity, 1.0f);
  QVERIFY(c.backend.isEmpty()); // the GPU
  for (const char *b : {"gl", "cpu", "auto"}) {
    const CommandLine with =
        CommandLine::parse({QStringLiteral("--backend"), QString::fromLatin1(b)});
    QVERIFY2(with.error.isEmpty(), qPrintable(with.error));
    QCOMPARE(with.backend, QString::fromLatin1(b));
  }
}

void CommandLineTest::batchArguments() {
  const CommandLine c = CommandLine::parse(
      {QStringLiteral("--screenshot"), QStringLiteral("out.png"), QStringLiteral("--size"),
       QStringLiteral("320x200"), QStringLiteral("--view"), QStringLiteral("left"),
       QStringLiteral("--filter"), QStringLiteral("gauss0.6:face-divided:c1-soft"),
       QStringLiteral("--transparent"), QStringLiteral("head.nrrd")});
  QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
  QVERIFY(c.batch());
  QCOMPARE(c.screenshot, QStringLiteral("out.png"));
  QCOMPARE(c.size, QSize(320, 200));
  QVERIFY(c.view == btv::StandardView::Left);
  QVERIFY(c.filter->filter == btv::FilterKind::Gauss06);
  QVERIFY(c.filter->partition == btv::PartitionKind::FaceDivided);
  QVERIFY(c.filter->continuity == btv::Continuity::C1Soft);
  QVERIFY(c.transparent);
  QCOMPARE(c.path, QStringLiteral("head.nrrd"));
}

void CommandLineTest::layoutFromFilters() {
  const CommandLine c = CommandLine::parse(
      {QStringLiteral("--partition"), QStringLiteral("freudenthal"), QStringLiteral("--layout"),
       QStringLiteral("2x2"), QStringLiteral("--filters"),
       QStringLiteral("bspline,catmull-rom,gauss0.5,gauss0.7:face-divided")});
  QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
  QCOMPARE(c.layout, QStringLiteral("2x2"));
  QCOMPARE(c.filters.size(), std::size_t{4});
  QVERIFY(c.filters[1].filter == btv::FilterKind::CatmullRom);
  QVERIFY(c.filters[1].partition == btv::PartitionKind::Freudenthal);
  QVERIFY(c.filters[3].filter == btv::FilterKind::Gauss07);
  QVERIFY(c.filters[3].partition == btv::PartitionKind::FaceDivided);
  QVERIFY(c.marchingCubesViews.empty());
  // "mc" is the marching-cubes reference, with the first view's filter for its geometry.
  const CommandLine mc =
      CommandLine::parse({QStringLiteral("--filters"), QStringLiteral("gauss0.7:face-divided,mc")});
  QVERIFY2(mc.error.isEmpty(), qPrintable(mc.error));
  QCOMPARE(mc.layout, QStringLiteral("1x2"));
  QCOMPARE(mc.marchingCubesViews, std::vector<int>{1});
  QVERIFY(mc.filters[1] == mc.filters[0]);
  // Two filters and no --layout: side by side.
  const CommandLine two =
      CommandLine::parse({QStringLiteral("--filters"), QStringLiteral("bspline,catmull-rom")});
  QCOMPARE(two.layout, QStringLiteral("1x2"));
}

void CommandLineTest::isoLists() {
  // Several values after one --iso, negative ones too; the list ends at the next option or at a
  // word that is not an isosurface (the path).
  const CommandLine c = CommandLine::parse(
      {QStringLiteral("--iso"), QStringLiteral("-500:skin"), QStringLiteral("300"),
       QStringLiteral("head.nrrd"), QStringLiteral("--iso"), QStringLiteral("1200:#ff0000:0.5")});
  QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
  QCOMPARE(c.path, QStringLiteral("head.nrrd"));
  QCOMPARE(c.surfaces.size(), std::size_t{3});
  QCOMPARE(c.surfaces[0].value, -500.0f);
  QCOMPARE(c.surfaces[1].value, 300.0f);
  QCOMPARE(c.surfaces[2].value, 1200.0f);
  QCOMPARE(toQColor(c.surfaces[2].color), QColor(255, 0, 0));
  QCOMPARE(c.surfaces[2].opacity, 0.5f);
  const CommandLine sample = CommandLine::parse({QStringLiteral("--sample")});
  QCOMPARE(sample.path, QStringLiteral(":sample"));
  QVERIFY(CommandLine::parse({QStringLiteral("--help")}).help);
  QVERIFY(CommandLine::parse({QStringLiteral("--version")}).version);
}

void CommandLineTest::usageListsEveryOption() {
  // The usage text is QCommandLineParser's, from the same options that parse() reads.
  const QString usage = CommandLine::usage();
  for (const char *option :
       {"--sample",    "--series",      "--filter",      "--partition", "--continuity",
        "--iso",       "--layout",      "--filters",     "--view",      "--azimuth",
        "--elevation", "--zoom",        "--perspective", "--phong",     "--screenshot",
        "--size",      "--transparent", "--help",        "--version",   "PATH"})
    QVERIFY2(usage.contains(QLatin1String(option)), option);
}

void CommandLineTest::errors_data() {
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("message");
  QTest::newRow("size") << QStringList{"--size", "0x10"} << "--size";
  QTest::newRow("view") << QStringList{"--view", "top"} << "--view";
  QTest::newRow("filter") << QStringList{"--filter", "lanczos"} << "lanczos";
  QTest::newRow("partition") << QStringList{"--partition", "cubes"} << "cubes";
  QTest::newRow("iso") << QStringList{"--iso", "abc"} << "--iso";
  QTest::newRow("opacity") << QStringList{"--iso", "3:red:2"} << "--iso";
  QTest::newRow("five isos") << QStringList{"--iso", "1", "2", "3", "4", "5"} << "at most";
  QTest::newRow("layout") << QStringList{"--layout", "3x3"} << "--layout";
  QTest::newRow("send alone") << QStringList{"--send", "A@h:104"} << "--screenshot";
  QTest::newRow("option") << QStringList{"--frobnicate"} << "--frobnicate";
  QTest::newRow("two paths") << QStringList{"a", "b"} << "only one scan";
  QTest::newRow("sample and path") << QStringList{"--sample", "a"} << "only one scan";
  QTest::newRow("missing value") << QStringList{"--series"} << "series";
  QTest::newRow("azimuth") << QStringList{"--azimuth", "east"} << "--azimuth";
  QTest::newRow("backend") << QStringList{"--backend", "vulkan"} << "vulkan";
}

void CommandLineTest::errors() {
  QFETCH(QStringList, args);
  QFETCH(QString, message);
  const CommandLine c = CommandLine::parse(args);
  QVERIFY2(c.error.contains(message), qPrintable(c.error));
}

} // namespace btview

namespace btview {

void CommandLineTest::mprCursorWindowAndOrientation() {
  const CommandLine c = CommandLine::parse(
      {QStringLiteral("chest"), QStringLiteral("--layout"), QStringLiteral("mpr"),
       QStringLiteral("--cursor"), QStringLiteral("-12.5"), QStringLiteral("40"),
       QStringLiteral("-540"), QStringLiteral("--window"), QStringLiteral("1500/-600"),
       QStringLiteral("--orientation"), QStringLiteral("lpi")});
  QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
  QCOMPARE(c.path, QStringLiteral("chest")); // the cursor's three numbers are not the path
  QCOMPARE(c.layout, QStringLiteral("mpr"));
  QVERIFY(c.cursor.has_value());
  QCOMPARE((*c.cursor)[0], -12.5);
  QCOMPARE((*c.cursor)[2], -540.0);
  QCOMPARE(c.window, QStringLiteral("1500/-600"));
  QCOMPARE(c.orientation, QStringLiteral("LPI"));
  const CommandLine clip = CommandLine::parse(
      {QStringLiteral("--clip-box"), QStringLiteral("10"), QStringLiteral("-10"),
       QStringLiteral("0"), QStringLiteral("50"), QStringLiteral("-600"), QStringLiteral("-500"),
       QStringLiteral("--clip-plane"), QStringLiteral("0"), QStringLiteral("2"),
       QStringLiteral("0"), QStringLiteral("30"), QStringLiteral("scan.nrrd")});
  QVERIFY2(clip.error.isEmpty(), qPrintable(clip.error));
  QCOMPARE(clip.path, QStringLiteral("scan.nrrd"));
  QVERIFY(clip.clipping.box.has_value());
  QCOMPARE(clip.clipping.box->first, Eigen::Vector3d(-10, 0, -600));
  QCOMPARE(clip.clipping.box->second, Eigen::Vector3d(10, 50, -500));
  QVERIFY(clip.clipping.plane.has_value());
  QCOMPARE(clip.clipping.plane->normal, Eigen::Vector3d(0, 1, 0));
  QCOMPARE(clip.clipping.plane->offset, 15.0);
  QVERIFY(!clip.clipping.caps);
  QVERIFY(CommandLine::parse({QStringLiteral("--clip-plane"), QStringLiteral("0"),
                              QStringLiteral("1"), QStringLiteral("0"), QStringLiteral("3"),
                              QStringLiteral("--caps"), QStringLiteral("scan.nrrd")})
              .clipping.caps);
  for (const QStringList &bad :
       {QStringList{QStringLiteral("--cursor"), QStringLiteral("1"), QStringLiteral("two"),
                    QStringLiteral("3")},
        QStringList{QStringLiteral("--orientation"), QStringLiteral("LPL")},
        QStringList{QStringLiteral("--layout"), QStringLiteral("3x3")}})
    QVERIFY2(!CommandLine::parse(bad).error.isEmpty(), qPrintable(bad.join(' ')));
}

} // namespace btview
