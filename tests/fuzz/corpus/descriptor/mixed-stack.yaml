# Mixed stacks on one host: the flight processes on Cyclone DDS, the ground
# console on Fast DDS (mvip-ground ... --dds fast), crossing vendors on
# loopback. One process per component (co-location is tested on Fast DDS).
name: mixed-stack
computers:
  - {name: sim, loopback: true}
partitions:
  - {name: flight, computer: sim, dds: cyclone, domain: 0}
processes:
  - {name: health, partition: flight, component: health, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - {name: allocation, partition: flight, component: allocation, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: control, partition: flight, component: control, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: sensing, partition: flight, component: sensing, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}}
  - {name: calibration, partition: flight, component: calibration, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - name: plant
    partition: flight
    components: [{component: plant, parameters: {pacing: realtime, excitation: "worst-case:x@20"}}]
