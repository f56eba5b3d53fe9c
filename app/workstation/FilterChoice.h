#pragma once
/// @file FilterChoice.h
/// @brief Which prefit filter a view converts its scan with: filter, partition and continuity.

#include "core/Kernels.h"
#include "core/Partition.h"
#include "scene/Pipeline.h"

#include <QCoreApplication>
#include <QString>

#include <optional>

namespace btview {

/// @brief A (filter, partition, continuity) triple from the prefit library, with the names used
/// on the command line and the one-line trade-offs shown beside the choice.
///
/// Usage:
/// @code
///   auto c = FilterChoice::parse("catmull-rom:face-divided:c1-soft");
///   if (c) label->setText(FilterChoice::filterTradeOff(c->filter));
/// @endcode
struct FilterChoice : btv::FilterSpec {
  Q_DECLARE_TR_FUNCTIONS(btview::FilterChoice)

public:
  FilterChoice() = default;
  FilterChoice(const btv::FilterSpec &spec) : btv::FilterSpec(spec) {} // NOLINT: a view of it
  FilterChoice(btv::FilterKind f, btv::PartitionKind p, btv::Continuity c)
      : btv::FilterSpec{f, p, c} {}

  /// The engine's spec of the same triple (what the pipeline converts with).
  [[nodiscard]] btv::FilterSpec spec() const { return *this; }

  /// "bspline:face-centered:c0", the form parse() accepts.
  [[nodiscard]] QString id() const;
  /// Whether the library holds a usable fit for this triple (exact C1 exists only face-centred).
  [[nodiscard]] bool usable() const;

  /// "FILTER[:PARTITION[:CONTINUITY]]"; missing parts come from `defaults`.
  static std::optional<FilterChoice> parse(const QString &text, const FilterChoice &defaults);
  static std::optional<FilterChoice> parse(const QString &text);

  /// "Cubic B-spline, face-centred, C0": short enough for a view's caption.
  [[nodiscard]] QString caption() const;
  static QString filterName(btv::FilterKind f);
  static QString partitionName(btv::PartitionKind p);
  static QString continuityName(btv::Continuity c);
  static QString filterTradeOff(btv::FilterKind f);
  static QString partitionTradeOff(btv::PartitionKind p);
  static QString continuityTradeOff(btv::Continuity c);
};

} // namespace btview
