# The same simulation with the flight loop (sensing, control, allocation) in
# one process on one participant (mvip-host): no DDS hop inside the loop.
# Health and calibration stay separate so that FDIR still sees the loop
# process from outside.
name: sim-colocated
computers:
  - name: sim
    loopback: true
partitions:
  - name: flight
    computer: sim
    dds: fast
    domain: 0
    # The loop threads (plant, sensing, control, allocation) at SCHED_FIFO 80
    # where the system allows it (root or CAP_SYS_NICE); elsewhere a warning
    # and normal scheduling (docs/deployment.md, "Real-time settings").
    priority: 80
    realtime: optional
processes:
  - {name: health, partition: flight, component: health, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - name: flight-loop
    partition: flight
    restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}
    components:
      - {component: allocation}
      - {component: control}
      - {component: sensing}
  - {name: calibration, partition: flight, component: calibration, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - name: plant
    partition: flight
    restart: {policy: never}
    components:
      - component: plant
        parameters: {pacing: realtime, excitation: "worst-case:x@20"}
