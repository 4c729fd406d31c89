student: Chen Wei
id: cwei
p1:
  ode:
    - '$M\ddot{z}_b + c(\dot{z}_b - \dot{z}_w) + k(z_b - z_w) = 0$'
    - '$m\ddot{z}_w + c(\dot{z}_w - \dot{z}_b) + k(z_w - z_b) + k_t (z_w - r) = 0$'
  order: 4
  classification: 'linear, time-invariant'
  state:
    - '\dot{x}_1 = x_2'
    - '\dot{x}_2 = \frac{1}{M}\left(-k x_1 - c x_2 + k x_3 + c x_4\right)'
    - '\dot{x}_3 = x_4'
    - '\dot{x}_4 = \frac{1}{m}\left(k x_1 + c x_2 - (k + k_t) x_3 - c x_4 + k_t r\right)'
  A: '\begin{bmatrix} 0 & 1 & 0 & 0 \\ -\frac{k}{M} & -\frac{c}{M} & \frac{k}{M} & \frac{c}{M} \\ 0 & 0 & 0 & 1 \\ \frac{k}{m} & \frac{c}{m} & -\frac{k + k_t}{m} & -\frac{c}{m} \end{bmatrix}'
  B: '\begin{bmatrix} 0 \\ 0 \\ 0 \\ \frac{k_t}{m} \end{bmatrix}'
  C: '\begin{bmatrix} 1 & 0 & 0 & 0 \end{bmatrix}'
  D: '\begin{bmatrix} 0 \end{bmatrix}'
p2:
  ode:
    - '\[ C \dot{v}_C = i_L \]'
    - '\[ L \frac{d i_L}{dt} + R i_L + v_C = v_s \]'
  order: 2
  classification: LTI
  state:
    - '\dot{x}_1 = \frac{x_2}{C}'
    - '\dot{x}_2 = -\frac{x_1}{L} - \frac{R}{L} x_2 + \frac{v_s}{L}'
  A: '\begin{pmatrix} 0 & 1/C \\ -1/L & -R/L \end{pmatrix}'
  B: '\begin{pmatrix} 0 \\ 1/L \end{pmatrix}'
  C: '\begin{pmatrix} 1 & 0 \end{pmatrix}'
  D: '\begin{pmatrix} 0 \end{pmatrix}'
p3:
  ode: '\left(J_m + \frac{J_L}{N^2}\right)\ddot{\theta}_m + B_m\dot{\theta}_m + \frac{K_L}{N^2}\theta_m = T \tag{3}'
  order: 2
  classification: LTI
  state:
    - '\dot{x}_1 = x_2'
    - '\dot{x}_2 = \frac{N^2 T - N^2 B_m x_2 - K_L x_1}{N^2 J_m + J_L}'
  A: '\begin{bmatrix} 0 & 1 \\ -\frac{K_L}{N^2 J_m + J_L} & -\frac{N^2 B_m}{N^2 J_m + J_L} \end{bmatrix}'
  B: '\begin{bmatrix} 0 \\ \frac{N^2}{N^2 J_m + J_L} \end{bmatrix}'
  C: '\begin{bmatrix} \frac{1}{N} & 0 \end{bmatrix}'
  D: '\begin{bmatrix} 0 \end{bmatrix}'
p4:
  ode: '\boxed{A \dot{h}_{T1} + \frac{h_{T1}}{R} = q_{in}}'
  order: 1
  classification: LTI
  state: '\dot{x}_1 = -\frac{1}{AR} x_1 + \frac{1}{A} q_{in}'
  A: '\begin{bmatrix} -\frac{1}{AR} \end{bmatrix}'
  B: '\begin{bmatrix} \frac{1}{A} \end{bmatrix}'
  C: '\begin{bmatrix} \frac{1}{R} \end{bmatrix}'
  D: '\begin{bmatrix} 0 \end{bmatrix}'
