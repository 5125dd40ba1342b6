# Sourced by the scan2solid process tests.
# expect_solid JSON GENUS: the summary's crust is one closed, oriented
# 2-manifold of that genus, one component, no crossing or touching triangle
# pairs left by the repair; each miss calls fail (defined by the caller).
expect_solid() {
  local crust
  crust=$(grep -o '"crust": {[^}]*}' "$1")
  echo "$crust"
  grep -q '"closed_2_manifold": true' <<<"$crust" || fail "crust not a closed 2-manifold"
  grep -q '"oriented": true' <<<"$crust" || fail "crust not oriented"
  grep -q "\"genus\": $2," <<<"$crust" || fail "genus is not $2"
  grep -q '"components": 1[,}]' <<<"$crust" || fail "not one component"
  grep -q '"self_intersections_left": 0[,}]' <<<"$crust" || fail "crossing or touching triangles left"
}
