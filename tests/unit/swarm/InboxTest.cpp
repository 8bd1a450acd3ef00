// Inbox: the runs of envelopes read in order as one sequence, empty runs skipped wherever they
// lie, and copies of a one-run Inbox (a driver's span) reading their own copy of the run.

#include <gtest/gtest.h>

#include <vector>

#include "swarmplan/swarm/Inbox.hpp"

namespace swarmplan {
namespace {

Envelope from(int rover) {
  return Envelope{RoverId{rover}, SimTime{0.0}, PartDoneMessage{rover}};
}
std::vector<int> senders(const Inbox& inbox) {
  std::vector<int> out;
  for (const Envelope& e : inbox) out.push_back(e.from.value);
  return out;
}

TEST(Inbox, ReadsItsRunsInOrderSkippingEmptyOnes) {
  const std::vector<Envelope> a{from(1), from(2)}, b{from(3)}, c{from(4), from(5), from(6)};
  const std::vector<Inbox::Run> runs{Inbox::Run(),  Inbox::Run(a), Inbox::Run(), Inbox::Run(),
                                     Inbox::Run(b), Inbox::Run(c), Inbox::Run()};
  const Inbox inbox{std::span<const Inbox::Run>(runs)};
  EXPECT_EQ(senders(inbox), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(inbox.size(), 6u);
  EXPECT_FALSE(inbox.empty());
  // As a forward range: a second pass reads the same, post-increment returns the old place.
  auto it = inbox.begin();
  EXPECT_EQ((it++)->from.value, 1);
  EXPECT_EQ(it->from.value, 2);
  EXPECT_EQ(senders(inbox), senders(inbox));

  const std::vector<Inbox::Run> none{Inbox::Run(), Inbox::Run()};
  const Inbox empty{std::span<const Inbox::Run>(none)};
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(empty.begin() == empty.end());
  EXPECT_TRUE(Inbox().begin() == Inbox().end());
}

TEST(Inbox, CopiesOfOneRunReadTheRun) {
  const std::vector<Envelope> a{from(7), from(8)};
  Inbox copy;
  {
    const Inbox original = Inbox::Run(a);
    copy = original;
    const Inbox constructed(original);
    EXPECT_EQ(senders(constructed), (std::vector<int>{7, 8}));
  }
  EXPECT_EQ(senders(copy), (std::vector<int>{7, 8}));  // the original is gone
  std::vector<Inbox> many(3, Inbox::Run(a));
  many.reserve(64);  // moved storage: each still reads its own run
  for (const Inbox& i : many) EXPECT_EQ(senders(i), (std::vector<int>{7, 8}));
}

}  // namespace
}  // namespace swarmplan
