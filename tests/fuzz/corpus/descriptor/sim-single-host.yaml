# The README demo: the whole flight software in simulation on one host, on
# loopback only, one process per component, Fast DDS. The plant runs in real
# time at 2 kHz and the station shakes the stator at the paper's worst case
# (0.1 g at 3 Hz) from 20 s. Ground (mvip-ground) joins on the same domain.
#   mvip-launch deployment/sim-single-host.yaml [--domain N] [--run-for S]
name: sim-single-host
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
  # start order: the consumers first, the plant (which drives the loop) last
  - {name: health, partition: flight, component: health, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - {name: allocation, partition: flight, component: allocation, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: control, partition: flight, component: control, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: sensing, partition: flight, component: sensing, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: calibration, partition: flight, component: calibration, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - name: plant
    partition: flight
    restart: {policy: never}
    components:
      - component: plant
        parameters: {pacing: realtime, excitation: "worst-case:x@20"}
