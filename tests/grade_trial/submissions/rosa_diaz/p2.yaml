ode:
  - "C*v_C' = i_L"
  - "L*i_L' + R*i_L + v_C = v_s"
order: 2
