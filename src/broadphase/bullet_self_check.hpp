#pragma once

namespace hf {

// Start-up check that the Bullet library linked is the double build the
// headers were compiled for: a define/library mismatch links silently and
// returns garbage boxes. Throws std::runtime_error with what it saw.
void check_bullet_precision();

}  // namespace hf
