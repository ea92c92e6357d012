<mujoco model="springworm">
  <compiler angle="radian"/>

  <option timestep="0.001" impratio="10" integrator="discrete" cone="elliptic" iterations="50"/>

  <worldbody>
    <body name="tail" quat="0.5 0.5 0.5 0.5">
      <inertial pos="0 0 -0.013" mass="0.236185" diaginertia="7.09341e-05 7.94368e-05 0.000114943"/>
      <joint name="root" type="free"/>
      <geom size="0.028 0.026 0.0015" pos="0 0 -0.0015" type="box" conaffinity="0" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.78 0.78 0.8 1" mass="0"/>
      <geom size="0.0015 0.0220462" pos="0 0.02 0.00142576" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
      <geom size="0.0015 0.0151073" pos="-0.022 0.00493091 0.00392576" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
      <geom size="0.01 0.00035" pos="0 -0.03 -0.0153" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
      <geom size="0.003 0.00718401" pos="0 -0.028 -0.0084" quat="0.990067 -0.140595 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
      <geom size="0.0154 0.012 0.01" pos="0 0.004 -0.013" type="box" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
      <site name="tail_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
      <site name="tail_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
      <site name="tail_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
      <site name="tail_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
      <site name="tail_origin" size="0.002" group="3"/>
      <body name="seg1" pos="0 0 0.01">
        <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
        <joint name="j1_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
        <joint name="j1_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
        <joint name="j1_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
        <joint name="j1_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
        <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
        <geom size="0.0015 0.00494342" pos="-0.022 -0.0150691 -0.00464849" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00287122" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.0015 0.0200508" pos="0.022 0 -1.97014e-05" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.0015 0.0220462" pos="0 0.02 0.00283181" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.0015 0.00522049" pos="-0.022 0.0147927 0.00462878" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <site name="seg1_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="seg1_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="seg1_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="seg1_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <body name="seg2" pos="0 0 0.01">
          <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
          <joint name="j2_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
          <joint name="j2_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
          <joint name="j2_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
          <joint name="j2_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
          <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
          <geom size="0.0015 0.0148303" pos="-0.022 -0.00520727 -0.00394546" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00146516" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0200508" pos="0.022 0 0.00138635" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0169154" pos="0.00512 0.02 0.00390606" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <site name="seg2_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="seg2_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="seg2_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="seg2_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <body name="seg3" pos="0 0 0.01">
            <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
            <joint name="j3_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
            <joint name="j3_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
            <joint name="j3_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
            <joint name="j3_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
            <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
            <geom size="0.0015 0.00513074" pos="-0.01688 0.02 -0.00466819" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00291062" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0220462" pos="0 -0.02 -5.91041e-05" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0200508" pos="0.022 0 0.00279241" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.00604465" pos="0.015968 0.02 0.00460908" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <site name="seg3_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="seg3_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="seg3_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="seg3_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <body name="seg4" pos="0 0 0.01">
              <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
              <joint name="j4_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
              <joint name="j4_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
              <joint name="j4_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
              <joint name="j4_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
              <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
              <geom size="0.0015 0.0160015" pos="-0.006032 0.02 -0.00396516" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00150456" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0220462" pos="0 -0.02 0.00134695" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0156615" pos="0.022 -0.00437818 0.00388635" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <site name="seg4_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="seg4_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="seg4_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="seg4_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <body name="seg5" pos="0 0 0.01">
                <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                <joint name="j5_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                <joint name="j5_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                <joint name="j5_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                <joint name="j5_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                <geom size="0.0015 0.00438929" pos="0.022 0.0156218 -0.00468789" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0220462" pos="0 0.02 -0.00295002" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0200508" pos="-0.022 0 -9.85068e-05" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0220462" pos="0 -0.02 0.00275301" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.00577462" pos="0.022 -0.01424 0.00458938" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <site name="seg5_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="seg5_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="seg5_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="seg5_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <body name="seg6" pos="0 0 0.01">
                  <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                  <joint name="j6_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                  <joint name="j6_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                  <joint name="j6_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                  <joint name="j6_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                  <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                  <geom size="0.0015 0.0142761" pos="0.022 0.00576 -0.00398486" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0220462" pos="0 0.02 -0.00154397" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0200508" pos="-0.022 0 0.00130755" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0175247" pos="-0.004512 -0.02 0.00386665" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <site name="seg6_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="seg6_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="seg6_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="seg6_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <body name="seg7" pos="0 0 0.01">
                    <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                    <joint name="j7_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                    <joint name="j7_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                    <joint name="j7_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                    <joint name="j7_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                    <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                    <geom size="0.0015 0.00452147" pos="0.017488 -0.02 -0.00470759" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0200508" pos="0.022 0 -0.00298942" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0220462" pos="0 0.02 -0.00013791" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0200508" pos="-0.022 0 0.0027136" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.00665393" pos="-0.01536 -0.02 0.00456968" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <site name="seg7_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="seg7_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="seg7_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="seg7_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <body name="seg8" pos="0 0 0.01">
                      <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                      <joint name="j8_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                      <joint name="j8_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                      <joint name="j8_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                      <joint name="j8_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                      <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                      <geom size="0.0015 0.0153922" pos="0.00664 -0.02 -0.00400456" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0200508" pos="0.022 0 -0.00158337" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0220462" pos="0 0.02 0.00126815" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0162156" pos="-0.022 0.00382545 0.00384695" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <site name="seg8_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="seg8_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="seg8_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="seg8_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <body name="seg9" pos="0 0 0.01">
                        <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                        <joint name="j9_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                        <joint name="j9_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                        <joint name="j9_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                        <joint name="j9_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                        <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                        <geom size="0.0015 0.00383516" pos="-0.022 -0.0161745 -0.00472729" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00302883" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0200508" pos="0.022 0 -0.000177312" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0220462" pos="0 0.02 0.0026742" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.00632875" pos="-0.022 0.0136873 0.00454998" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <site name="seg9_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="seg9_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="seg9_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="seg9_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <body name="seg10" pos="0 0 0.01">
                          <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                          <joint name="j10_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                          <joint name="j10_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                          <joint name="j10_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                          <joint name="j10_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                          <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                          <geom size="0.0015 0.013722" pos="-0.022 -0.00631273 -0.00402426" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00162277" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.0200508" pos="0.022 0 0.00122874" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.018134" pos="0.003904 0.02 0.00382725" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <site name="seg10_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="seg10_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="seg10_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="seg10_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <body name="head" pos="0 0 0.01">
                            <inertial pos="0 0 0.013" mass="0.222086" diaginertia="6.54727e-05 7.33207e-05 0.000106093"/>
                            <joint name="j11_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                            <joint name="j11_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                            <joint name="j11_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                            <joint name="j11_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                            <geom size="0.0015 0.00391219" pos="-0.018096 0.02 -0.00474699" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00306823" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.0015 0.0126986" pos="-0.009328 -0.02 -0.000821236" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.028 0.026 0.0015" pos="0 0 0.0015" type="box" conaffinity="0" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.78 0.78 0.8 1" mass="0"/>
                            <geom size="0.0055 0.0125" pos="-0.0132 0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                            <geom size="0.004 0.003" pos="-0.0132 0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                            <geom size="0.0055 0.0125" pos="-0.0132 -0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                            <geom size="0.004 0.003" pos="-0.0132 -0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                            <geom size="0.0055 0.0125" pos="0.0132 -0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                            <geom size="0.004 0.003" pos="0.0132 -0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                            <geom size="0.0055 0.0125" pos="0.0132 0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                            <geom size="0.004 0.003" pos="0.0132 0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                            <geom size="0.01 0.00035" pos="0 -0.03 0.0153" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                            <geom size="0.003 0.00718401" pos="0 -0.028 0.0084" quat="0.140595 -0.990067 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                            <geom size="0.008 0.006 0.008" pos="0 0.028 0.015" type="box" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                            <site name="head_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="head_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="head_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="head_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="head_origin" size="0.002" group="3"/>
                            <camera name="head_camera" quat="0 0 0.984808 0.173648" pos="0 0.028 0.024" fovy="70"/>
                            <light name="head_lamp" castshadow="false" pos="0 0.032 0.024" dir="0 -0.34202 0.939693" cutoff="50" exponent="4" diffuse="0.9 0.9 0.85"/>
                            <body name="reel1_drum" pos="-0.022 0.02 0.06">
                              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="reel1_wind" type="slide" armature="0.01"/>
                              <site name="reel1_end" size="0.001" group="3"/>
                            </body>
                            <body name="reel2_drum" pos="-0.022 -0.02 0.06">
                              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="reel2_wind" type="slide" armature="0.01"/>
                              <site name="reel2_end" size="0.001" group="3"/>
                            </body>
                            <body name="reel3_drum" pos="0.022 -0.02 0.06">
                              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="reel3_wind" type="slide" armature="0.01"/>
                              <site name="reel3_end" size="0.001" group="3"/>
                            </body>
                            <body name="reel4_drum" pos="0.022 0.02 0.06">
                              <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="reel4_wind" type="slide" armature="0.01"/>
                              <site name="reel4_end" size="0.001" group="3"/>
                            </body>
                            <body name="head_tab0" pos="0 -0.03 0.0253">
                              <inertial pos="0 0 0.00685" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                              <joint name="head_tab0_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="1 0 0" limited="true"/>
                              <geom size="0.00225 0.00035 0.01185" pos="0 0 0.00685" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.01 0.00475" pos="0 -0.0051 0.0137" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                              <body name="head_magnet0" pos="0 -0.00535 0.0137">
                                <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                <geom size="0.0015" pos="0.0055 -0.0035 0" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00275 -0.0035 0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00275 -0.0035 -0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                              </body>
                            </body>
                            <body name="head_tab1" pos="0.00951057 -0.03 0.0183902">
                              <inertial pos="0.00651474 0 0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                              <joint name="head_tab1_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.309017 0 -0.951057" limited="true"/>
                              <geom size="0.00225 0.00035 0.01185" pos="0.00651474 0 0.00211677" quat="0.809017 0 0.587785 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.01 0.00475" pos="0.0130295 -0.0051 0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                              <body name="head_magnet1" pos="0.0130295 -0.00535 0.00423353">
                                <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                <geom size="0.0015" pos="0.00169959 -0.0035 0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00537981 -0.0035 -0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="0.00368022 -0.0035 -0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                              </body>
                            </body>
                            <body name="head_tab2" pos="0.00587785 -0.03 0.00720983">
                              <inertial pos="0.00402633 0 -0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                              <joint name="head_tab2_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.809017 0 -0.587785" limited="true"/>
                              <geom size="0.00225 0.00035 0.01185" pos="0.00402633 0 -0.00554177" quat="0.309017 0 0.951057 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.01 0.00475" pos="0.00805266 -0.0051 -0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                              <body name="head_magnet2" pos="0.00805266 -0.00535 -0.0110835">
                                <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00444959 -0.0035 0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.000574907 -0.0035 -0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="0.0050245 -0.0035 0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                              </body>
                            </body>
                            <body name="head_tab3" pos="-0.00587785 -0.03 0.00720983">
                              <inertial pos="-0.00402633 0 -0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                              <joint name="head_tab3_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.809017 0 0.587785" limited="true"/>
                              <geom size="0.00225 0.00035 0.01185" pos="-0.00402633 0 -0.00554177" quat="-0.309017 0 0.951057 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.01 0.00475" pos="-0.00805266 -0.0051 -0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                              <body name="head_magnet3" pos="-0.00805266 -0.00535 -0.0110835">
                                <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00444959 -0.0035 -0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="0.0050245 -0.0035 -0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.000574907 -0.0035 0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                              </body>
                            </body>
                            <body name="head_tab4" pos="-0.00951057 -0.03 0.0183902">
                              <inertial pos="-0.00651474 0 0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                              <joint name="head_tab4_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.309017 0 0.951057" limited="true"/>
                              <geom size="0.00225 0.00035 0.01185" pos="-0.00651474 0 0.00211677" quat="-0.809017 0 0.587785 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.01 0.00475" pos="-0.0130295 -0.0051 0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                              <body name="head_magnet4" pos="-0.0130295 -0.00535 0.00423353">
                                <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                <geom size="0.0015" pos="0.00169959 -0.0035 -0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="0.00368022 -0.0035 0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                <geom size="0.0015" pos="-0.00537981 -0.0035 0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="tail_tab0" pos="0 -0.03 -0.0253">
        <inertial pos="0 0 -0.00685" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
        <joint name="tail_tab0_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-1 0 0" limited="true"/>
        <geom size="0.00225 0.00035 0.01185" pos="0 0 -0.00685" quat="0 0 1 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.01 0.00475" pos="0 -0.0051 -0.0137" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
        <body name="tail_magnet0" pos="0 -0.00535 -0.0137">
          <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
          <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
          <geom size="0.0015" pos="0.0055 -0.0035 0" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.00275 -0.0035 0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.00275 -0.0035 -0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
        </body>
      </body>
      <body name="tail_tab1" pos="0.00951057 -0.03 -0.0183902">
        <inertial pos="0.00651474 0 -0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
        <joint name="tail_tab1_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.309017 0 -0.951057" limited="true"/>
        <geom size="0.00225 0.00035 0.01185" pos="0.00651474 0 -0.00211677" quat="0.587785 0 0.809017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.01 0.00475" pos="0.0130295 -0.0051 -0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
        <body name="tail_magnet1" pos="0.0130295 -0.00535 -0.00423353">
          <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
          <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
          <geom size="0.0015" pos="0.00169959 -0.0035 0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.00537981 -0.0035 -0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="0.00368022 -0.0035 -0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
        </body>
      </body>
      <body name="tail_tab2" pos="0.00587785 -0.03 -0.00720983">
        <inertial pos="0.00402633 0 0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
        <joint name="tail_tab2_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.809017 0 -0.587785" limited="true"/>
        <geom size="0.00225 0.00035 0.01185" pos="0.00402633 0 0.00554177" quat="0.951057 0 0.309017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.01 0.00475" pos="0.00805266 -0.0051 0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
        <body name="tail_magnet2" pos="0.00805266 -0.00535 0.0110835">
          <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
          <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
          <geom size="0.0015" pos="-0.00444959 -0.0035 0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.000574907 -0.0035 -0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="0.0050245 -0.0035 0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
        </body>
      </body>
      <body name="tail_tab3" pos="-0.00587785 -0.03 -0.00720983">
        <inertial pos="-0.00402633 0 0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
        <joint name="tail_tab3_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.809017 0 0.587785" limited="true"/>
        <geom size="0.00225 0.00035 0.01185" pos="-0.00402633 0 0.00554177" quat="0.951057 0 -0.309017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.01 0.00475" pos="-0.00805266 -0.0051 0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
        <body name="tail_magnet3" pos="-0.00805266 -0.00535 0.0110835">
          <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
          <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
          <geom size="0.0015" pos="-0.00444959 -0.0035 -0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="0.0050245 -0.0035 -0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.000574907 -0.0035 0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
        </body>
      </body>
      <body name="tail_tab4" pos="-0.00951057 -0.03 -0.0183902">
        <inertial pos="-0.00651474 0 -0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
        <joint name="tail_tab4_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.309017 0 0.951057" limited="true"/>
        <geom size="0.00225 0.00035 0.01185" pos="-0.00651474 0 -0.00211677" quat="0.587785 0 -0.809017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.01 0.00475" pos="-0.0130295 -0.0051 -0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
        <body name="tail_magnet4" pos="-0.0130295 -0.00535 -0.00423353">
          <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
          <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
          <geom size="0.0015" pos="0.00169959 -0.0035 -0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="0.00368022 -0.0035 0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          <geom size="0.0015" pos="-0.00537981 -0.0035 0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="cable1" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="tail_c1"/>
      <site site="seg1_c1"/>
      <site site="seg2_c1"/>
      <site site="seg3_c1"/>
      <site site="seg4_c1"/>
      <site site="seg5_c1"/>
      <site site="seg6_c1"/>
      <site site="seg7_c1"/>
      <site site="seg8_c1"/>
      <site site="seg9_c1"/>
      <site site="seg10_c1"/>
      <site site="head_c1"/>
      <site site="reel1_end"/>
    </spatial>
    <spatial name="cable2" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="tail_c2"/>
      <site site="seg1_c2"/>
      <site site="seg2_c2"/>
      <site site="seg3_c2"/>
      <site site="seg4_c2"/>
      <site site="seg5_c2"/>
      <site site="seg6_c2"/>
      <site site="seg7_c2"/>
      <site site="seg8_c2"/>
      <site site="seg9_c2"/>
      <site site="seg10_c2"/>
      <site site="head_c2"/>
      <site site="reel2_end"/>
    </spatial>
    <spatial name="cable3" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="tail_c3"/>
      <site site="seg1_c3"/>
      <site site="seg2_c3"/>
      <site site="seg3_c3"/>
      <site site="seg4_c3"/>
      <site site="seg5_c3"/>
      <site site="seg6_c3"/>
      <site site="seg7_c3"/>
      <site site="seg8_c3"/>
      <site site="seg9_c3"/>
      <site site="seg10_c3"/>
      <site site="head_c3"/>
      <site site="reel3_end"/>
    </spatial>
    <spatial name="cable4" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="tail_c4"/>
      <site site="seg1_c4"/>
      <site site="seg2_c4"/>
      <site site="seg3_c4"/>
      <site site="seg4_c4"/>
      <site site="seg5_c4"/>
      <site site="seg6_c4"/>
      <site site="seg7_c4"/>
      <site site="seg8_c4"/>
      <site site="seg9_c4"/>
      <site site="seg10_c4"/>
      <site site="head_c4"/>
      <site site="reel4_end"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="reel1" joint="reel1_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="reel2" joint="reel2_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="reel3" joint="reel3_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="reel4" joint="reel4_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="head_magnet0" body="head_magnet0" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="head_magnet1" body="head_magnet1" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="head_magnet2" body="head_magnet2" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="head_magnet3" body="head_magnet3" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="head_magnet4" body="head_magnet4" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="tail_magnet0" body="tail_magnet0" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="tail_magnet1" body="tail_magnet1" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="tail_magnet2" body="tail_magnet2" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="tail_magnet3" body="tail_magnet3" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="tail_magnet4" body="tail_magnet4" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
  </actuator>

  <sensor>

    <tendonpos tendon="cable1" name="cable1_length"/>

    <actuatorfrc actuator="reel1" name="reel1_torque"/>

    <tendonpos tendon="cable2" name="cable2_length"/>

    <actuatorfrc actuator="reel2" name="reel2_torque"/>

    <tendonpos tendon="cable3" name="cable3_length"/>

    <actuatorfrc actuator="reel3" name="reel3_torque"/>

    <tendonpos tendon="cable4" name="cable4_length"/>

    <actuatorfrc actuator="reel4" name="reel4_torque"/>
    <framepos objtype="site" objname="head_origin" reftype="site" refname="tail_origin" name="head_pos"/>
    <framequat objtype="site" objname="head_origin" reftype="site" refname="tail_origin" name="head_quat"/>
    <accelerometer site="tail_origin" name="tail_accel"/>
    <gyro site="tail_origin" name="tail_gyro"/>
    <accelerometer site="head_origin" name="head_accel"/>
    <gyro site="head_origin" name="head_gyro"/>
  </sensor>
</mujoco>
