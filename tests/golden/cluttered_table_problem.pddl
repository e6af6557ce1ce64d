(define (problem test-table-seed0)
  (:domain cluttered-table)
  (:objects
    base_init bp_b1 bp_b2 bpd_b1 bpd_b2 - bpose
    left right - gripper
    b1 b2 - obj
    gp_b1 gp_b2 - gpose
    pdp_b1 pdp_b2 - loc
  )
  (:init
    (empty left)
    (empty right)
    (is-bpfg bp_b1 b1)
    (is-bpfg bp_b2 b2)
    (is-bpfpd bpd_b1 b1)
    (is-bpfpd bpd_b2 b2)
    (is-gpfg gp_b1 b1)
    (is-gpfg gp_b2 b2)
    (is-pdp pdp_b1 b1)
    (is-pdp pdp_b2 b2)
    (on-table b1)
    (on-table b2)
    (robot-at base_init)
  )
  (:goal (and
    (holding b1)
  ))
)
