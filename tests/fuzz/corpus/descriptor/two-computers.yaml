# A spacecraft bus with two onboard computers and a ground station:
# computer A runs the flight loop (plant stands in for the hardware in
# simulation), computer B runs health and calibration, the ground station
# runs the console. Addresses are examples: use your bus's (docs/deployment.md).
#   on A: mvip-launch two-computers.yaml --computer obc-a   (likewise obc-b)
#   on the ground station: mvip-launch two-computers.yaml --computer ground --dds-config-only --run-dir DIR,
#   then mvip-ground with MVIP_FASTDDS_PROFILE=DIR/ground-fastdds.xml
name: two-computers
computers:
  - {name: obc-a, interface: eth0, address: 10.42.0.1}
  - {name: obc-b, interface: eth0, address: 10.42.0.2}
  - {name: ground, interface: eth0, address: 10.42.0.3}
partitions:
  - {name: loop, computer: obc-a, cpus: [1], priority: 80, dds: fast, domain: 0}
  - {name: io, computer: obc-a, cpus: [0], dds: fast, domain: 0}
  - {name: fdir, computer: obc-b, dds: fast, domain: 0}
processes:
  - name: flight-loop
    partition: loop
    restart: {policy: on-failure, max_restarts: 3, backoff_ms: 500}
    components: [{component: allocation}, {component: control}, {component: sensing}]
  - name: plant
    partition: io
    components: [{component: plant, parameters: {pacing: realtime}}]
  - {name: health, partition: fdir, component: health, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
  - {name: calibration, partition: fdir, component: calibration, restart: {policy: on-failure, max_restarts: 3, backoff_ms: 1000}}
