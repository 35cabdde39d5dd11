<?xml version="1.0" encoding="UTF-8" ?>
<!-- rigorpush QoS, loaded by every node before its participant is made.
     Roles (see common/include/rigorpush/common/dds/participant.hpp):
       lockstep        the per-step barrier traffic (world, each robot's state
                       and gc_reply): best-effort, volatile, keep-last 8
       lockstep_keyed  the same for the many-to-one keyed topics (commands,
                       gc_request), readers sized for 1024 robots
       step            other per-step traffic (contacts): reliable, volatile
       latched         state late joiners need (fleet, run status, plans,
                       reports): reliable, transient-local, keep-last 1
       collect         (reader only) one latched sample from each of many
                       writers, all kept
     The lockstep roles are best-effort on purpose: the lockstep protocol
     repairs a lost sample itself (physics re-sends a stalled step, a robot
     re-sends an unanswered request, both idempotent), which costs nothing
     while nothing is lost, whereas reliable endpoints pay heartbeats and
     acknacks on every sample (measured: 48 robots 51 -> 68 steps/s).
     Reliable writers heartbeat every 20 ms, so a lost reliable sample is
     repaired within a step or two instead of after Fast DDS's default 3 s.
     Each role has a "_no_sharing" twin with data-sharing off. The udp
     transport uses them for every endpoint, so that every user sample really
     crosses UDPv4 and can be captured. With shm, the readers of the nodes that
     must outlive a crashed writer (controller, physics server, planner) use
     them too: Fast DDS 2.9's data-sharing listener locks a mutex in the
     reader's segment that every writer takes to notify it, and when a writer
     is killed holding it the reader's process aborts ("Interprocess mutex
     timeout when locking", uncaught in DataSharingListener::run). The SHM
     transport behind them marks such a port as broken and rebuilds it.
     Robots keep data-sharing: the one-to-many world traffic is where it
     saves most, and a robot reads only from the controller and the physics
     server, without which the run is over anyway. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
<profiles>
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>rp_udp4</transport_id>
      <type>UDPv4</type>
      <!-- 212 KB default buffers overflow at ~48 participants (TOOLCHAIN.md) -->
      <sendBufferSize>4194304</sendBufferSize>
      <receiveBufferSize>4194304</receiveBufferSize>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>rp_shm</transport_id>
      <type>SHM</type>
      <segment_size>2097152</segment_size>
    </transport_descriptor>
    <!-- A robot sends two samples of at most a few hundred bytes a step
         (its request and its command) and its discovery data: 256 KiB is
         four of Fast DDS's largest (64 KiB) messages in flight, and saves
         each robot 1.75 MiB of shared memory (336 MiB at 192 robots). -->
    <transport_descriptor>
      <transport_id>rp_shm_robot</transport_id>
      <type>SHM</type>
      <segment_size>262144</segment_size>
    </transport_descriptor>
  </transport_descriptors>

  <participant profile_name="rp_participant_shm">
    <rtps>
      <!-- Each process numbers its participants from 0 and, where that
           participant id's ports are taken, tries the next: 100 tries by
           default, so on one host and domain the 101st process found no
           free port and was never discovered (98 of 192 robots registered).
           1200 tries: more than the 1000 robots a run takes and its nodes. -->
      <builtin><mutation_tries>1200</mutation_tries></builtin>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>rp_shm</transport_id>
        <transport_id>rp_udp4</transport_id>
      </userTransports>
    </rtps>
  </participant>

  <participant profile_name="rp_participant_shm_robot">
    <rtps>
      <!-- 1200 port tries: see rp_participant_shm -->
      <builtin><mutation_tries>1200</mutation_tries></builtin>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>rp_shm_robot</transport_id>
        <transport_id>rp_udp4</transport_id>
      </userTransports>
    </rtps>
  </participant>

  <participant profile_name="rp_participant_udp">
    <rtps>
      <!-- 1200 port tries: see rp_participant_shm -->
      <builtin><mutation_tries>1200</mutation_tries></builtin>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>rp_udp4</transport_id>
      </userTransports>
    </rtps>
  </participant>

  <!-- ===== shared memory + data-sharing ===== -->

  <data_writer profile_name="rp_writer_lockstep">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_lockstep">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_writer profile_name="rp_writer_lockstep_keyed">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_lockstep_keyed">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      <resourceLimitsQos>
        <max_samples>8192</max_samples>
        <max_instances>1024</max_instances>
        <max_samples_per_instance>8</max_samples_per_instance>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_reader profile_name="rp_reader_step">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Latched: late joiners get the last sample (their readers keep 1). The
       writer keeps 8 so that a status that quickly follows another (planning,
       then running) does not replace it before every reader had it: a
       recorder hears every status. Reliable writers never share data
       (qos_profile_name): the writers are the _no_sharing profiles below. -->
  <data_reader profile_name="rp_reader_latched">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_reader profile_name="rp_reader_collect">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>2048</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>2048</max_samples_per_instance>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- ===== data-sharing off: the udp transport, and the readers of nodes that
       must outlive their writers ===== -->

  <!-- A tool's reader of the best-effort per-step topics (rp_record, rp_view):
       not in the lockstep, so it may fall behind for a moment; 1024 samples
       per instance (a second of a fast run) wait for it. Allocated as they
       come: preallocating 64 k world samples of a large fleet would take GBs. -->
  <data_reader profile_name="rp_reader_record">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
      <resourceLimitsQos>
        <max_samples>1048576</max_samples>
        <max_instances>1024</max_instances>
        <max_samples_per_instance>1024</max_samples_per_instance>
        <allocated_samples>64</allocated_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <data_writer profile_name="rp_writer_lockstep_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_lockstep_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_writer profile_name="rp_writer_lockstep_keyed_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_lockstep_keyed_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      <resourceLimitsQos>
        <max_samples>8192</max_samples>
        <max_instances>1024</max_instances>
        <max_samples_per_instance>8</max_samples_per_instance>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_writer profile_name="rp_writer_step_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
      <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_step_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_writer profile_name="rp_writer_latched_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
      <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>

  <data_reader profile_name="rp_reader_latched_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <data_reader profile_name="rp_reader_collect_no_sharing">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>2048</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>2048</max_samples_per_instance>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>
  <!-- A tool's reader of the best-effort per-step topics (rp_record, rp_view):
       not in the lockstep, so it may fall behind for a moment; 1024 samples
       per instance (a second of a fast run) wait for it. Allocated as they
       come: preallocating 64 k world samples of a large fleet would take GBs. -->
  <data_reader profile_name="rp_reader_record_no_sharing">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
      <resourceLimitsQos>
        <max_samples>1048576</max_samples>
        <max_instances>1024</max_instances>
        <max_samples_per_instance>1024</max_samples_per_instance>
        <allocated_samples>64</allocated_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

</profiles>
</dds>
