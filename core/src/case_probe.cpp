#include "ikb/core/case_probe.hpp"

namespace ikb {
namespace {
CaseProbe* g_probe = nullptr;
}  // namespace

CaseProbe* case_probe() { return g_probe; }
void set_case_probe(CaseProbe* probe) { g_probe = probe; }

}  // namespace ikb
