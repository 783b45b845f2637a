# Claims ledger for "granular-rotation-book".
#
# One entry per number or checkable claim stated in Fleischmann, Plesha & Drugan,
# "Direct micromechanics derivation and DEM confirmation of the elastic moduli of
# isotropic particulate materials, Part II: Particle rotation"
# (read from a plain-text transcription of the paper, whose figures are missing; slips
# listed in the transcription's reading notes are entered as corrected, and the `where` says so).
#
# Keys, in order: id, where, statement, kind, stated, tolerance, status, reason, notebook; optionally
#   statement_tex right after statement and reason_tex right after reason: the same text as MyST with its
#   mathematics in $...$, which the book shows in place of the plain text (the command line prints the plain one).
#   kind: exact  -> `stated` is a sympy-parsable string in the symbols
#                   K_n K_t R D alpha alpha_star xi nu nu_s mu beta delta11 theta2 theta3
#                   (nu is the overall Poisson's ratio nu-bar in Section 3 and 5 entries;
#                   theta2/theta3 stand for the small rotations dtheta2/dtheta3 of Appendix A)
#         number -> a float; `tolerance` is half a unit in the last stated digit
#         count  -> an int
#         claim  -> true, or a short string (formulas with symbols outside the list above)
#   status: reproduced | by construction | differs | not reproducible here | not comparable | pending; all but
#           reproduced give
#           a `reason` (pending ones name the issue that will check them). `by construction`: the value is
#           computed and must agree, but the check cannot fail (it counts our own inputs or compares a value
#           with one derived from itself); the reason says why. A reproduced claim resting on a threshold the
#           book chose states it in its `reason` ("criterion (ours): ...").
# The file ends with the line "# end of the ledger: N entries"; derivations.paper checks N on load.
# Entries whose id starts with lit- are not the paper's: they are statements of the jamming literature that
# chapter 13 compares our packings with (issue 15); their `where` names the paper and says that only its abstract
# can be read here. Their status may also be `not comparable`: the statement concerns a regime or a quantity our
# data do not cover (the reason says which).
# Entries whose id starts with tool- are not the paper's either: they are the book's own claims about its command
# granular-moduli on the packings its users have (issue 22), each against an outside engine (LAMMPS's strain probe,
# jax-md's athermal_moduli) whose results the package stores; the value is a relative deviation, stated 0 with
# the issue's tolerance.
# Issues: #3 rotation in the elementary cells, #4 isotropic homogenization,
#         #5 array solver and DEM, #6 random packings.

- id: count-fcc-cell
  where: Fig. 1 (left); Section 2.1 (implied by the single FCC elementary cell; the number itself is not printed)
  statement: A single FCC elementary cell holds 14 spheres (8 corner and 6 face-centred spheres)
  kind: count
  stated: 14
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-bcc-cell
  where: Fig. 1 (center); Section 2.2 (implied by the single BCC elementary cell; the number itself is not printed)
  statement: A single BCC elementary cell holds 9 spheres (8 corner spheres and 1 body-centred sphere)
  kind: count
  stated: 9
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-sc-cell
  where: Fig. 1 (right); Section 2.3 (implied by the single SC elementary cell; the number itself is not printed)
  statement: A single SC elementary cell holds 8 spheres (the 8 corner spheres)
  kind: count
  stated: 8
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-fcc-2
  where: Section 2.1; Fig. 3 caption
  statement: A 2x2x2 array of FCC elementary cells contains 63 spheres
  statement_tex: 'A $2\times2\times2$ array of FCC elementary cells contains 63 spheres'
  kind: count
  stated: 63
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-fcc-3
  where: Section 2.1; Fig. 3 caption
  statement: A 3x3x3 array of FCC elementary cells contains 172 spheres
  statement_tex: 'A $3\times3\times3$ array of FCC elementary cells contains 172 spheres'
  kind: count
  stated: 172
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-fcc-7
  where: Section 2.1; Fig. 3 caption
  statement: A 7x7x7 array of FCC elementary cells contains 1688 spheres
  statement_tex: 'A $7\times7\times7$ array of FCC elementary cells contains 1688 spheres'
  kind: count
  stated: 1688
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-bcc-9
  where: Section 2.2; Fig. 5 caption
  statement: A 9x9x9 array of BCC elementary cells contains 1729 spheres
  statement_tex: 'A $9\times9\times9$ array of BCC elementary cells contains 1729 spheres'
  kind: count
  stated: 1729
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-bcc-18
  where: Section 2.2; Fig. 5 caption (printed there as '18 x 18')
  statement: An 18x18x18 array of BCC elementary cells contains 12 691 spheres
  statement_tex: 'An $18\times18\times18$ array of BCC elementary cells contains 12 691 spheres'
  kind: count
  stated: 12691
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: count-bcc-27
  where: Section 2.2; Fig. 5 caption
  statement: A 27x27x27 array of BCC elementary cells contains 41 635 spheres
  statement_tex: 'A $27\times27\times27$ array of BCC elementary cells contains 41 635 spheres'
  kind: count
  stated: 41635
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq1-fcc-C1
  where: Section 2, Eq. (1); Section 2.1
  statement: 'FCC without rotation: C1 = (K_n + K_t)/(sqrt(2) R)'
  statement_tex: 'FCC without rotation: $C_1 = \frac{K_n + K_t}{\sqrt2\,R}$'
  kind: exact
  stated: (K_n + K_t)/(sqrt(2)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq1-fcc-C2
  where: Section 2, Eq. (1); Section 2.1
  statement: 'FCC without rotation: C2 = (K_n - K_t)/(2 sqrt(2) R)'
  statement_tex: 'FCC without rotation: $C_2 = \frac{K_n - K_t}{2\sqrt2\,R}$'
  kind: exact
  stated: (K_n - K_t)/(2*sqrt(2)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq1-fcc-C3
  where: Section 2, Eq. (1); Section 2.1
  statement: 'FCC without rotation: C3 = C1/2 = (K_n + K_t)/(2 sqrt(2) R)'
  statement_tex: 'FCC without rotation: $C_3 = C_1/2 = \frac{K_n + K_t}{2\sqrt2\,R}$'
  kind: exact
  stated: (K_n + K_t)/(2*sqrt(2)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq2-bcc-C1
  where: Section 2, Eq. (2)
  statement: 'BCC without rotation: C1 = (K_n + 2 K_t)/(2 sqrt(3) R)'
  statement_tex: 'BCC without rotation: $C_1 = \frac{K_n + 2K_t}{2\sqrt3\,R}$'
  kind: exact
  stated: (K_n + 2*K_t)/(2*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq2-bcc-C2
  where: Section 2, Eq. (2)
  statement: 'BCC without rotation: C2 = (K_n - K_t)/(2 sqrt(3) R)'
  statement_tex: 'BCC without rotation: $C_2 = \frac{K_n - K_t}{2\sqrt3\,R}$'
  kind: exact
  stated: (K_n - K_t)/(2*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq2-bcc-C3
  where: Section 2, Eq. (2)
  statement: 'BCC without rotation: C3 = (C1 + C2)/2 = (2 K_n + K_t)/(4 sqrt(3) R)'
  statement_tex: 'BCC without rotation: $C_3 = (C_1 + C_2)/2 = \frac{2K_n + K_t}{4\sqrt3\,R}$'
  kind: exact
  stated: (2*K_n + K_t)/(4*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq3-sc-C1
  where: Section 2, Eq. (3); restated unchanged in Eq. (8)
  statement: 'SC without rotation: C1 = K_n/(2R)'
  statement_tex: 'SC without rotation: $C_1 = K_n/(2R)$'
  kind: exact
  stated: K_n/(2*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq3-sc-C2
  where: Section 2, Eq. (3); Section 2.3 (no Poisson effect); restated unchanged in Eq. (8)
  statement: 'SC without rotation: C2 = 0, so a single SC cell shows no Poisson effect under loading along the principal axes'
  statement_tex: 'SC without rotation: $C_2 = 0$, so a single SC cell shows no Poisson effect under loading along the principal axes'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq3-sc-C3
  where: Section 2, Eq. (3)
  statement: 'SC without rotation: C3 = K_t/(4R)'
  statement_tex: 'SC without rotation: $C_3 = K_t/(4R)$'
  kind: exact
  stated: K_t/(4*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq4-fcc-nu
  where: Section 2.1, Eq. (4); Fig. 2 caption
  statement: 'Single FCC cell without rotation, laterally confined: nu = C2/(C1 + C2) = (1 - alpha)/(3 + alpha)'
  statement_tex: 'Single FCC cell without rotation, laterally confined: $\nu = \frac{C_2}{C_1 + C_2} = \frac{1 - \alpha}{3 + \alpha}$'
  kind: exact
  stated: (1 - alpha)/(3 + alpha)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: eq6-bcc-nu
  where: Section 2.2, Eq. (6); Fig. 4 caption
  statement: 'Single BCC cell without rotation, laterally confined: nu = C2/(C1 + C2) = (1 - alpha)/(2 + alpha)'
  statement_tex: 'Single BCC cell without rotation, laterally confined: $\nu = \frac{C_2}{C_1 + C_2} = \frac{1 - \alpha}{2 + \alpha}$'
  kind: exact
  stated: (1 - alpha)/(2 + alpha)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: s21-fcc-F11
  where: Section 2.1; Appendix A (first paragraph)
  statement: 'FCC cell as a material element (face contacts at half weight), uniaxial strain, no rotation: F11 = -2(K_n + K_t) delta11'
  statement_tex: 'FCC cell as a material element (face contacts at half weight), uniaxial strain, no rotation: $F_{11} = -2(K_n + K_t)\,\delta_{11}$'
  kind: exact
  stated: -2*(K_n + K_t)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: s21-fcc-F22
  where: Section 2.1; Appendix A (first paragraph)
  statement: 'FCC cell as a material element (face contacts at half weight), uniaxial strain, no rotation: F22 = F33 = -(K_n - K_t) delta11'
  statement_tex: 'FCC cell as a material element (face contacts at half weight), uniaxial strain, no rotation: $F_{22} = F_{33} = -(K_n - K_t)\,\delta_{11}$'
  kind: exact
  stated: -(K_n - K_t)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: appA-lone-F11-norot
  where: Appendix A (first paragraph)
  statement: 'Lone FCC cell (all contacts at full weight), uniaxial compression, no rotation: F11 = -3(K_n + K_t) delta11'
  statement_tex: 'Lone FCC cell (all contacts at full weight), uniaxial compression, no rotation: $F_{11} = -3(K_n + K_t)\,\delta_{11}$'
  kind: exact
  stated: -3*(K_n + K_t)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: appA-lone-F22-norot
  where: Appendix A (first paragraph)
  statement: 'Lone FCC cell (all contacts at full weight), uniaxial compression, no rotation: F22 = F33 = -(3/2)(K_n - K_t) delta11'
  statement_tex: 'Lone FCC cell (all contacts at full weight), uniaxial compression, no rotation: $F_{22} = F_{33} = -\tfrac32(K_n - K_t)\,\delta_{11}$'
  kind: exact
  stated: -3*(K_n - K_t)*delta11/2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/01-cubic-cells-without-rotation.ipynb

- id: s21-fcc-strain
  where: Section 2.1
  statement: The FCC cell under pure uniaxial strain has eps11 = -delta11/(sqrt(2) D), eps22 = eps33 = 0 (cell edge sqrt(2) D)
  statement_tex: 'The FCC cell under pure uniaxial strain has $\varepsilon_{11} = -\delta_{11}/(\sqrt2\,D)$, $\varepsilon_{22} = \varepsilon_{33} = 0$ (cell edge $\sqrt2\,D$)'
  kind: exact
  stated: -delta11/(sqrt(2)*D)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-face-area
  where: Section 2.1
  statement: 'Cell stresses follow from face forces over the face area 2 D^2: sigma11 = F11/(2 D^2) = C1 eps11, sigma22 = sigma33 = F22/(2 D^2) = C2 eps11'
  statement_tex: 'Cell stresses follow from face forces over the face area $2D^2$: $\sigma_{11} = F_{11}/(2D^2) = C_1\varepsilon_{11}$, $\sigma_{22} = \sigma_{33} = F_{22}/(2D^2) = C_2\varepsilon_{11}$'
  kind: exact
  stated: 2*D**2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-rot-corner-count
  where: Section 2.1; Appendix A (second paragraph)
  statement: With rotation unrestrained and uniaxial strain along a principal axis, by symmetry only the eight corner spheres of the FCC cell rotate
  kind: count
  stated: 8
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-corner-contacts
  where: Section 2.1
  statement: 'Each FCC corner sphere touches three face-centred spheres: two on faces parallel to the deformation axis and one on a face normal to it'
  kind: count
  stated: 3
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-rot-F11
  where: Section 2.1; Appendix A (last paragraph)
  statement: 'FCC cell with unrestrained rotation, reported in material-element form: F11 = -2(K_n + xi K_t) delta11 with xi = 11/15 (Appendix A: the lone-cell xi paired with the material-element factor ''for consistency of presentation'')'
  statement_tex: 'FCC cell with unrestrained rotation, reported in material-element form: $F_{11} = -2(K_n + \xi K_t)\,\delta_{11}$ with $\xi = 11/15$ (Appendix A: the lone-cell $\xi$ paired with the material-element factor ''for consistency of presentation'')'
  kind: exact
  stated: -2*(K_n + 11*K_t/15)*delta11
  tolerance: 0
  status: differs
  reason: 'no cell has these forces: the lone cell gives -3(K_n + 11/15 K_t) delta11, the material element -2(K_n + 4/5 K_t) delta11; the statement pairs the material element''s factor with the lone cell''s xi, as Appendix A''s last paragraph admits'
  reason_tex: 'no cell has these forces: the lone cell gives $-3(K_n + \tfrac{11}{15}K_t)\,\delta_{11}$, the material element $-2(K_n + \tfrac45 K_t)\,\delta_{11}$; the statement pairs the material element''s factor with the lone cell''s $\xi$, as Appendix A''s last paragraph admits'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-rot-F22
  where: Section 2.1; Appendix A (last paragraph)
  statement: 'FCC cell with unrestrained rotation, reported in material-element form: F22 = F33 = -(K_n - xi K_t) delta11 with xi = 11/15'
  statement_tex: 'FCC cell with unrestrained rotation, reported in material-element form: $F_{22} = F_{33} = -(K_n - \xi K_t)\,\delta_{11}$ with $\xi = 11/15$'
  kind: exact
  stated: -(K_n - 11*K_t/15)*delta11
  tolerance: 0
  status: differs
  reason: 'no cell has these forces: the lone cell gives -(3/2)(K_n - 11/15 K_t) delta11, the material element -(K_n - 4/5 K_t) delta11; the same mixing as s21-fcc-rot-F11'
  reason_tex: 'no cell has these forces: the lone cell gives $-\tfrac32(K_n - \tfrac{11}{15}K_t)\,\delta_{11}$, the material element $-(K_n - \tfrac45 K_t)\,\delta_{11}$; the same mixing as s21-fcc-rot-F11'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: eq5-fcc-C1
  where: Section 2.1, Eq. (5)
  statement: 'FCC with unrestrained rotation: C1 = (K_n + xi K_t)/(sqrt(2) R)'
  statement_tex: 'FCC with unrestrained rotation: $C_1 = \frac{K_n + \xi K_t}{\sqrt2\,R}$'
  kind: exact
  stated: (K_n + xi*K_t)/(sqrt(2)*R)
  tolerance: 0
  status: reproduced
  reason: 'checked at the xi read off F22 (4/5), not off F11, from which C1 itself is computed: read off its own force C1 would agree with Eq. (5) by construction; C2 and C3 are checked at the xi of F11'
  reason_tex: 'checked at the $\xi$ read off $F_{22}$ ($4/5$), not off $F_{11}$, from which $C_1$ itself is computed: read off its own force $C_1$ would agree with Eq. (5) by construction; $C_2$ and $C_3$ are checked at the $\xi$ of $F_{11}$'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: eq5-fcc-C2
  where: Section 2.1, Eq. (5)
  statement: 'FCC with unrestrained rotation: C2 = (K_n - xi K_t)/(2 sqrt(2) R)'
  statement_tex: 'FCC with unrestrained rotation: $C_2 = \frac{K_n - \xi K_t}{2\sqrt2\,R}$'
  kind: exact
  stated: (K_n - xi*K_t)/(2*sqrt(2)*R)
  tolerance: 0
  status: reproduced
  reason: 'checked at the xi read off F11 (4/5), a force C2 is not computed from'
  reason_tex: 'checked at the $\xi$ read off $F_{11}$ ($4/5$), a force $C_2$ is not computed from'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: eq5-fcc-C3
  where: Section 2.1, Eq. (5)
  statement: 'FCC with unrestrained rotation: C3 = C1/2 = (K_n + xi K_t)/(2 sqrt(2) R)'
  statement_tex: 'FCC with unrestrained rotation: $C_3 = C_1/2 = \frac{K_n + \xi K_t}{2\sqrt2\,R}$'
  kind: exact
  stated: (K_n + xi*K_t)/(2*sqrt(2)*R)
  tolerance: 0
  status: differs
  reason: 'with rotation free the shear modulus keeps more of K_t than C1 does: the exact pure-shear solve gives C3 = (K_n + 8/9 K_t)/(2 sqrt2 R) for the material element (xi from C1 is 4/5) and xi_C3 = 32/39 against 11/15 for the lone cell, so C3 = C1/2 fails (errata page)'
  reason_tex: 'with rotation free the shear modulus keeps more of $K_t$ than $C_1$ does: the exact pure-shear solve gives $C_3 = (K_n + \tfrac89 K_t)/(2\sqrt2\,R)$ for the material element ($\xi$ from $C_1$ is $4/5$) and $\xi_{C_3} = 32/39$ against $11/15$ for the lone cell, so $C_3 = C_1/2$ fails (errata page)'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-xi
  where: Section 2.1 (before and after Eq. (5)); Fig. 2 caption; Appendix A (after Eq. (A.16) and the two paragraphs after it)
  statement: 'Lone FCC cell with unrestrained rotation, every corner sphere keeping its three contacts: xi = 11/15 (valid only for the cell considered alone)'
  statement_tex: 'Lone FCC cell with unrestrained rotation, every corner sphere keeping its three contacts: $\xi = 11/15$ (valid only for the cell considered alone)'
  kind: exact
  stated: 11/15
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-xi-decimal
  where: Section 2.1 (after Eq. (5); Eq. (4)* with zeta = 0.733); Fig. 2 caption; Appendix A; Section 3
  statement: The lone-cell value is also printed as the decimal xi = 11/15 ~ 0.733
  statement_tex: 'The lone-cell value is also printed as the decimal $\xi = 11/15 \approx 0.733$'
  kind: number
  stated: 0.733
  tolerance: 0.0005
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-eq4star
  where: Section 2.1 (Eq. (4)*); Fig. 2 caption; Fig. 3 caption
  statement: 'Eq. (4)*: substituting Eq. (5) into nu = C2/(C1 + C2) gives Eq. (4) with alpha replaced by alpha* = xi alpha'
  statement_tex: 'Eq. (4)\*: substituting Eq. (5) into $\nu = C_2/(C_1 + C_2)$ gives Eq. (4) with $\alpha$ replaced by $\alpha^* = \xi\alpha$'
  kind: exact
  stated: (1 - alpha_star)/(3 + alpha_star)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-gaps-form
  where: Section 2.1
  statement: For sufficiently large deformation of the lone FCC cell with rotation, infinitesimal gaps form between the corner spheres and the face-centred spheres on the faces normal to the deformation axis
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'in our LAMMPS runs of the lone FCC cell (pre-compressed 1e-5 D and 0.01 D, loaded up to 0.45 of the overlap, rotation free and prohibited) the normal force of the 8 corner / face-centre contacts on the loaded faces changes by less than 4e-10 of its preload: both spheres ride on the same wall, so no gap opens at any deformation; such contacts only act as gaps when unloaded (zero overlap, hence zero friction)'
  reason_tex: 'in our LAMMPS runs of the lone FCC cell (pre-compressed $10^{-5}D$ and $0.01D$, loaded up to $0.45$ of the overlap, rotation free and prohibited) the normal force of the 8 corner / face-centre contacts on the loaded faces changes by less than $4\times10^{-10}$ of its preload: both spheres ride on the same wall, so no gap opens at any deformation; such contacts only act as gaps when unloaded (zero overlap, hence zero friction)'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s21-fcc-gap-xi
  where: Section 2.1; Section 3
  statement: With those gaps, rotation unrestrained and no tangential boundary force, the FCC cell moduli are again Eq. (5) but with xi = 0.5
  statement_tex: 'With those gaps, rotation unrestrained and no tangential boundary force, the FCC cell moduli are again Eq. (5) but with $\xi = 0.5$'
  kind: exact
  stated: 1/2
  tolerance: 0
  status: differs
  reason: the exact solve with the eight corner/face-centre gaps on the faces normal to the loading gives xi = 5/9 for the lone cell and 2/3 for the material element (an independent numpy solve agrees), not 1/2; only the corner spheres rotate, as the paper assumes (errata page)
  reason_tex: 'the exact solve with the eight corner/face-centre gaps on the faces normal to the loading gives $\xi = 5/9$ for the lone cell and $2/3$ for the material element (an independent numpy solve agrees), not $1/2$; only the corner spheres rotate, as the paper assumes (errata page)'
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: s21-fcc-gap-norot-xi
  where: Section 2.1
  statement: With rotation prohibited, such gaps may still form but do not affect the cubic moduli (xi = 1)
  statement_tex: 'With rotation prohibited, such gaps may still form but do not affect the cubic moduli ($\xi = 1$)'
  kind: exact
  stated: '1'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-disp
  where: Appendix A; Fig. A1 caption
  statement: Four spheres at one corner (corner Sphere 4 and face-centred Spheres 1-3) form a tetrahedron; under -delta11 along e1 (delta22 = delta33 = 0) Spheres 1 and 4 move -delta11/2 along e1 while Spheres 2 and 3 stay fixed
  statement_tex: 'Four spheres at one corner (corner Sphere 4 and face-centred Spheres 1-3) form a tetrahedron; under $-\delta_{11}$ along $\hat e_1$ ($\delta_{22} = \delta_{33} = 0$) Spheres 1 and 4 move $-\delta_{11}/2$ along $\hat e_1$ while Spheres 2 and 3 stay fixed'
  kind: exact
  stated: -delta11/2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a1
  where: Appendix A, Eq. (A.1)
  statement: (f12)11 = (f13)11 = -(1/4)(K_n + K_t) delta11
  statement_tex: '$(f_{12})_{11} = (f_{13})_{11} = -\tfrac14(K_n + K_t)\,\delta_{11}$'
  kind: exact
  stated: -(K_n + K_t)*delta11/4
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a2
  where: Appendix A, Eq. (A.2)
  statement: (f12)22 = (f13)33 = -(1/4)(K_n - K_t) delta11
  statement_tex: '$(f_{12})_{22} = (f_{13})_{33} = -\tfrac14(K_n - K_t)\,\delta_{11}$'
  kind: exact
  stated: -(K_n - K_t)*delta11/4
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a3
  where: Appendix A, Eq. (A.3)
  statement: (f12)33 = (f13)22 = 0
  statement_tex: '$(f_{12})_{33} = (f_{13})_{22} = 0$'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a4
  where: Appendix A, Eq. (A.4)
  statement: (f23)11 = (f23)22 = (f23)33 = 0, because Spheres 2 and 3 remain fixed
  statement_tex: '$(f_{23})_{11} = (f_{23})_{22} = (f_{23})_{33} = 0$, because Spheres 2 and 3 remain fixed'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a5
  where: Appendix A, Eq. (A.5)
  statement: (f24)11 = -(1/4)(K_n + K_t) delta11 - R dtheta2 K_t/sqrt(2) (theta2 stands for the small rotation dtheta2 of Sphere 4)
  statement_tex: '$(f_{24})_{11} = -\tfrac14(K_n + K_t)\,\delta_{11} - R\,\delta\theta_2 K_t/\sqrt2$ ($\delta\theta_2$ the small rotation of Sphere 4, written theta2 in the ledger''s plain text)'
  kind: exact
  stated: -(K_n + K_t)*delta11/4 - R*theta2*K_t/sqrt(2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a6
  where: Appendix A, Eq. (A.6)
  statement: (f24)22 = 0
  statement_tex: '$(f_{24})_{22} = 0$'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a7
  where: Appendix A, Eq. (A.7)
  statement: (f24)33 = -(1/4)(K_n - K_t) delta11 + R dtheta2 K_t/sqrt(2)
  statement_tex: '$(f_{24})_{33} = -\tfrac14(K_n - K_t)\,\delta_{11} + R\,\delta\theta_2 K_t/\sqrt2$'
  kind: exact
  stated: -(K_n - K_t)*delta11/4 + R*theta2*K_t/sqrt(2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a8
  where: Appendix A, Eq. (A.8)
  statement: (f34)11 = -(1/4)(K_n + K_t) delta11 + R dtheta3 K_t/sqrt(2) (theta3 stands for dtheta3)
  statement_tex: '$(f_{34})_{11} = -\tfrac14(K_n + K_t)\,\delta_{11} + R\,\delta\theta_3 K_t/\sqrt2$ ($\delta\theta_3$, written theta3 in the ledger''s plain text)'
  kind: exact
  stated: -(K_n + K_t)*delta11/4 + R*theta3*K_t/sqrt(2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a9
  where: Appendix A, Eq. (A.9)
  statement: (f34)22 = -(1/4)(K_n - K_t) delta11 - R dtheta3 K_t/sqrt(2)
  statement_tex: '$(f_{34})_{22} = -\tfrac14(K_n - K_t)\,\delta_{11} - R\,\delta\theta_3 K_t/\sqrt2$'
  kind: exact
  stated: -(K_n - K_t)*delta11/4 - R*theta3*K_t/sqrt(2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a10
  where: Appendix A, Eq. (A.10)
  statement: (f34)33 = 0
  statement_tex: '$(f_{34})_{33} = 0$'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-dtheta1
  where: Appendix A (after Eq. (A.10))
  statement: 'By symmetry the rotation of Sphere 4 about e1 vanishes: dtheta1 = 0'
  statement_tex: 'By symmetry the rotation of Sphere 4 about $\hat e_1$ vanishes: $\delta\theta_1 = 0$'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a11
  where: Appendix A, Eq. (A.11)
  statement: '(f14)11 = (f14)22 = (f14)33 = 0: the 1-4 tangential displacement from dtheta2, dtheta3 gives equal and opposite contributions'
  statement_tex: '$(f_{14})_{11} = (f_{14})_{22} = (f_{14})_{33} = 0$: the 1-4 tangential displacement from $\delta\theta_2$, $\delta\theta_3$ gives equal and opposite contributions'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-moment-theta2
  where: Appendix A (moment equilibrium, before Eq. (A.12))
  statement: 'Moment equilibrium of Sphere 4: R dtheta2 = -delta11/(5 sqrt(2))'
  statement_tex: 'Moment equilibrium of Sphere 4: $R\,\delta\theta_2 = -\delta_{11}/(5\sqrt2)$'
  kind: exact
  stated: -delta11/(5*sqrt(2))
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-moment-theta3
  where: Appendix A (moment equilibrium, before Eq. (A.12))
  statement: 'Moment equilibrium of Sphere 4: R dtheta3 = -R dtheta2 = delta11/(5 sqrt(2))'
  statement_tex: 'Moment equilibrium of Sphere 4: $R\,\delta\theta_3 = -R\,\delta\theta_2 = \delta_{11}/(5\sqrt2)$'
  kind: exact
  stated: delta11/(5*sqrt(2))
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a12
  where: Appendix A, Eq. (A.12)
  statement: (f24)11 = (f34)11 = -(1/4)(K_n + (3/5) K_t) delta11
  statement_tex: '$(f_{24})_{11} = (f_{34})_{11} = -\tfrac14(K_n + \tfrac35 K_t)\,\delta_{11}$'
  kind: exact
  stated: -(K_n + 3*K_t/5)*delta11/4
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a13
  where: Appendix A, Eq. (A.13)
  statement: (f24)33 = (f34)22 = -(1/4)(K_n - (3/5) K_t) delta11
  statement_tex: '$(f_{24})_{33} = (f_{34})_{22} = -\tfrac14(K_n - \tfrac35 K_t)\,\delta_{11}$'
  kind: exact
  stated: -(K_n - 3*K_t/5)*delta11/4
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a14
  where: Appendix A, Eq. (A.14)
  statement: 'Total face force by cell symmetry: F11 = 2(f12)11 + 2(f13)11 + 4(f24)11 + 4(f34)11'
  statement_tex: 'Total face force by cell symmetry: $F_{11} = 2(f_{12})_{11} + 2(f_{13})_{11} + 4(f_{24})_{11} + 4(f_{34})_{11}$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a15
  where: Appendix A, Eq. (A.15)
  statement: 'Total face force by cell symmetry: F22 = 2(f12)22 + 2(f23)22 + 4(f24)22 + 4(f34)22'
  statement_tex: 'Total face force by cell symmetry: $F_{22} = 2(f_{12})_{22} + 2(f_{23})_{22} + 4(f_{24})_{22} + 4(f_{34})_{22}$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-eq-a16
  where: Appendix A, Eq. (A.16)
  statement: 'Total face force by cell symmetry: F33 = 2(f13)33 + 2(f23)33 + 4(f24)33 + 4(f34)33'
  statement_tex: 'Total face force by cell symmetry: $F_{33} = 2(f_{13})_{33} + 2(f_{23})_{33} + 4(f_{24})_{33} + 4(f_{34})_{33}$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-lone-F11-rot
  where: Appendix A (after Eq. (A.16))
  statement: 'Lone FCC cell with unrestrained rotation: F11 = -3(K_n + xi K_t) delta11 with xi = 11/15'
  statement_tex: 'Lone FCC cell with unrestrained rotation: $F_{11} = -3(K_n + \xi K_t)\,\delta_{11}$ with $\xi = 11/15$'
  kind: exact
  stated: -3*(K_n + 11*K_t/15)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-lone-F22-rot
  where: Appendix A (after Eq. (A.16))
  statement: 'Lone FCC cell with unrestrained rotation: F22 = F33 = -(3/2)(K_n - xi K_t) delta11 with xi = 11/15'
  statement_tex: 'Lone FCC cell with unrestrained rotation: $F_{22} = F_{33} = -\tfrac32(K_n - \xi K_t)\,\delta_{11}$ with $\xi = 11/15$'
  kind: exact
  stated: -3*(K_n - 11*K_t/15)*delta11/2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-material-xi
  where: Appendix A (last two paragraphs)
  statement: 'FCC cell as a material element of a larger array (face contacts at half weight) with unrestrained rotation: xi = 4/5 (printed as 4/5 = 0.8)'
  statement_tex: 'FCC cell as a material element of a larger array (face contacts at half weight) with unrestrained rotation: $\xi = 4/5$ (printed as $4/5 = 0.8$)'
  kind: exact
  stated: 4/5
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-material-F11-rot
  where: Appendix A (penultimate paragraph)
  statement: 'FCC material element with unrestrained rotation: F11 = -2(K_n + xi K_t) delta11 with xi = 4/5'
  statement_tex: 'FCC material element with unrestrained rotation: $F_{11} = -2(K_n + \xi K_t)\,\delta_{11}$ with $\xi = 4/5$'
  kind: exact
  stated: -2*(K_n + 4*K_t/5)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-material-F22-rot
  where: Appendix A (penultimate paragraph)
  statement: 'FCC material element with unrestrained rotation: F22 = F33 = -(K_n - xi K_t) delta11 with xi = 4/5'
  statement_tex: 'FCC material element with unrestrained rotation: $F_{22} = F_{33} = -(K_n - \xi K_t)\,\delta_{11}$ with $\xi = 4/5$'
  kind: exact
  stated: -(K_n - 4*K_t/5)*delta11
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/02-fcc-with-rotation.ipynb

- id: appA-lone-dem
  where: Appendix A (first paragraph)
  statement: DEM on a lone FCC cell without rotation measures F11 = -3(K_n + K_t) delta11 and F22 = F33 = -(3/2)(K_n - K_t) delta11
  statement_tex: 'DEM on a lone FCC cell without rotation measures $F_{11} = -3(K_n + K_t)\,\delta_{11}$ and $F_{22} = F_{33} = -\tfrac32(K_n - K_t)\,\delta_{11}$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/08-dem-lammps.ipynb

- id: appA-array-xi-gt
  where: Appendix A (last paragraph)
  statement: In a larger FCC array rotation becomes partially restrained, giving xi > 0.8 even for a 2x2x2 array
  statement_tex: 'In a larger FCC array rotation becomes partially restrained, giving $\xi > 0.8$ even for a $2\times2\times2$ array'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion: the zeta fitted to the FCC 2x2x2 array (linearised fit, the verdicts'') exceeds the paper''s own material-element value 4/5 (no threshold of ours); the margin is computed in chapter 6'
  reason_tex: 'criterion: the $\zeta$ fitted to the FCC $2\times2\times2$ array (linearised fit, the verdicts'') exceeds the paper''s own material-element value $4/5$ (no threshold of ours); the margin is computed in chapter 6'
  notebook: notebooks/06-arrays.ipynb

- id: s21-fcc-norot-dem
  where: Section 2.1; Fig. 2 caption
  statement: 'Lone FCC cell with rotation prohibited: DEM nu(alpha) is in perfect agreement with Eq. (4)'
  statement_tex: 'Lone FCC cell with rotation prohibited: DEM $\nu(\alpha)$ is in perfect agreement with Eq. (4)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''perfect agreement'' is max |nu_DEM - nu_exact| < 1e-4 over the alphas, ten times the shift the DEM preload (overlap 1e-5 D) causes; the margin is computed in chapter 8'
  reason_tex: 'criterion (ours): ''perfect agreement'' is $\max\lvert\nu_{\rm DEM} - \nu_{\rm exact}\rvert < 10^{-4}$ over the values of $\alpha$, ten times the shift the DEM preload (overlap $10^{-5}D$) causes; the margin is computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s21-fcc-rot-dem
  where: Section 2.1 (twice); Fig. 2 caption; Appendix A (last paragraph)
  statement: 'Lone FCC cell with rotation unrestrained: DEM nu is consistently and significantly higher than Eq. (4) and agrees perfectly with Eq. (4)* with xi = 0.733 (11/15, not 4/5)'
  statement_tex: 'Lone FCC cell with rotation unrestrained: DEM $\nu$ is consistently and significantly higher than Eq. (4) and agrees perfectly with Eq. (4)\* with $\xi = 0.733$ ($11/15$, not $4/5$)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''agrees'' is max |nu_DEM - nu_exact| < 1e-4 (ten times the preload''s shift), ''significantly higher'' a rise of nu by rotation above 1e-3 at every alpha > 0; margins computed in chapter 8'
  reason_tex: 'criterion (ours): ''agrees'' is $\max\lvert\nu_{\rm DEM} - \nu_{\rm exact}\rvert < 10^{-4}$ (ten times the preload''s shift), ''significantly higher'' a rise of $\nu$ by rotation above $10^{-3}$ at every $\alpha > 0$; margins computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s21-fcc-noslip
  where: Section 2.1
  statement: No inter-particle slip occurred in any of the lone-FCC-cell DEM simulations of Fig. 2
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion: the largest |F_t|/|F_n| of every lone-FCC run stays below mu = 0.1, the low end of glass-bead friction coefficients (0.1-0.5; the paper does not give its own); the runs themselves use mu = 1e4 so that they cannot slip, hence the check reads the force ratio; the margin is computed in chapter 8'
  reason_tex: 'criterion: the largest $\lvert F_t\rvert/\lvert F_n\rvert$ of every lone-FCC run stays below $\mu = 0.1$, the low end of glass-bead friction coefficients ($0.1$ to $0.5$; the paper does not give its own); the runs themselves use $\mu = 10^4$ so that they cannot slip, hence the check reads the force ratio; the margin is computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s22-bcc-norot-dem
  where: Section 2.2; Fig. 4 caption
  statement: 'Lone BCC cell with rotation prohibited: DEM nu(alpha) is in perfect agreement with Eq. (6)'
  statement_tex: 'Lone BCC cell with rotation prohibited: DEM $\nu(\alpha)$ is in perfect agreement with Eq. (6)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''perfect agreement'' is max |nu_DEM - nu_exact| < 1e-4 over the alphas, ten times the shift the DEM preload (overlap 1e-5 D) causes; the margin is computed in chapter 8'
  reason_tex: 'criterion (ours): ''perfect agreement'' is $\max\lvert\nu_{\rm DEM} - \nu_{\rm exact}\rvert < 10^{-4}$ over the values of $\alpha$, ten times the shift the DEM preload (overlap $10^{-5}D$) causes; the margin is computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s22-bcc-rot-dem
  where: Section 2.2 (twice); Fig. 4 caption
  statement: 'Lone BCC cell with rotation unrestrained: DEM nu is consistently and significantly higher than Eq. (6) and agrees exactly with Eq. (6)* with xi = 0'
  statement_tex: 'Lone BCC cell with rotation unrestrained: DEM $\nu$ is consistently and significantly higher than Eq. (6) and agrees exactly with Eq. (6)\* with $\xi = 0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''agrees'' is max |nu_DEM - nu_exact| < 1e-4 (ten times the preload''s shift), ''significantly higher'' a rise of nu by rotation above 1e-3 at every alpha > 0; margins computed in chapter 8'
  reason_tex: 'criterion (ours): ''agrees'' is $\max\lvert\nu_{\rm DEM} - \nu_{\rm exact}\rvert < 10^{-4}$ (ten times the preload''s shift), ''significantly higher'' a rise of $\nu$ by rotation above $10^{-3}$ at every $\alpha > 0$; margins computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s22-bcc-noslip
  where: Section 2.2
  statement: No inter-particle slip occurred in either set of lone-BCC-cell DEM simulations of Fig. 4
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion: the largest |F_t|/|F_n| of every lone-BCC run stays below mu = 0.1, the low end of glass-bead friction coefficients (0.1-0.5; the paper does not give its own); the runs themselves use mu = 1e4 so that they cannot slip, hence the check reads the force ratio; the margin is computed in chapter 8'
  reason_tex: 'criterion: the largest $\lvert F_t\rvert/\lvert F_n\rvert$ of every lone-BCC run stays below $\mu = 0.1$, the low end of glass-bead friction coefficients ($0.1$ to $0.5$; the paper does not give its own); the runs themselves use $\mu = 10^4$ so that they cannot slip, hence the check reads the force ratio; the margin is computed in chapter 8'
  notebook: notebooks/08-dem-lammps.ipynb

- id: s22-bcc-precomp-001
  where: Section 2.2
  statement: 'Lone BCC cell with rotation: a pre-compression giving an initial overlap of 0.01 D yields DEM nu = 0.508 (geometric nonlinearity)'
  statement_tex: 'Lone BCC cell with rotation: a pre-compression giving an initial overlap of $0.01D$ yields DEM $\nu = 0.508$ (geometric nonlinearity)'
  kind: number
  stated: 0.508
  tolerance: 0.0005
  status: reproduced
  reason: ''
  notebook: notebooks/07-bcc-precompression.ipynb

- id: s22-bcc-precomp-0001
  where: Section 2.2
  statement: 'Lone BCC cell with rotation: an initial overlap of 0.001 D yields DEM nu = 0.5008'
  statement_tex: 'Lone BCC cell with rotation: an initial overlap of $0.001D$ yields DEM $\nu = 0.5008$'
  kind: number
  stated: 0.5008
  tolerance: 5.0e-05
  status: reproduced
  reason: ''
  notebook: notebooks/07-bcc-precompression.ipynb

- id: s22-bcc-precomp-limit
  where: Section 2.2
  statement: Reducing the initial overlap further brings the DEM nu arbitrarily close to the theoretical 0.5
  statement_tex: 'Reducing the initial overlap further brings the DEM $\nu$ arbitrarily close to the theoretical $0.5$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): nu - 1/2 falls strictly with the overlap (delta0/D from 1e-2 to 1e-6), is 0 to 1e-12 at no overlap, and its ratio to delta0/D settles (the last two ratios within 1e-3 of each other: a linear approach to 1/2); the numbers are shown in chapter 7'
  reason_tex: 'criterion (ours): $\nu - 1/2$ falls strictly with the overlap ($\delta_0/D$ from $10^{-2}$ to $10^{-6}$), is $0$ to $10^{-12}$ at no overlap, and its ratio to $\delta_0/D$ settles (the last two ratios within $10^{-3}$ of each other: a linear approach to $1/2$); the numbers are shown in chapter 7'
  notebook: notebooks/07-bcc-precompression.ipynb

- id: fig3-fcc-zeta-2
  where: Fig. 3 caption; Section 3
  statement: '2x2x2 FCC array with unrestrained rotation: Eq. (4)* fits the DEM with zeta = 0.92'
  statement_tex: '$2\times2\times2$ FCC array with unrestrained rotation: Eq. (4)\* fits the DEM with $\zeta = 0.92$'
  kind: number
  stated: 0.92
  tolerance: 0.005
  status: reproduced
  reason: 'zeta = 0.9210 by the linearised fit of Eq. (4)* (1 - 3 nu = zeta alpha (1 + nu), least squares over alpha in (0, 2]), the fit every verdict uses; least squares in nu itself gives 0.9214'
  reason_tex: '$\zeta = 0.9210$ by the linearised fit of Eq. (4)\* ($1 - 3\nu = \zeta\alpha(1 + \nu)$, least squares over $\alpha \in (0, 2]$), the fit every verdict uses; least squares in $\nu$ itself gives $0.9214$'
  notebook: notebooks/06-arrays.ipynb

- id: fig3-fcc-zeta-3
  where: Fig. 3 caption; Section 3
  statement: '3x3x3 FCC array with unrestrained rotation: Eq. (4)* fits the DEM with zeta = 0.97'
  statement_tex: '$3\times3\times3$ FCC array with unrestrained rotation: Eq. (4)\* fits the DEM with $\zeta = 0.97$'
  kind: number
  stated: 0.97
  tolerance: 0.005
  status: reproduced
  reason: 'zeta = 0.9662 by the linearised fit (the verdicts''); least squares in nu gives 0.9665'
  reason_tex: '$\zeta = 0.9662$ by the linearised fit (the verdicts''); least squares in $\nu$ gives $0.9665$'
  notebook: notebooks/06-arrays.ipynb

- id: fig3-fcc-zeta-7
  where: Fig. 3 caption; Section 2.1; Section 3
  statement: '7x7x7 FCC array with unrestrained rotation: zeta = 1 (matches the lone cell without rotation)'
  statement_tex: '$7\times7\times7$ FCC array with unrestrained rotation: $\zeta = 1$ (matches the lone cell without rotation)'
  kind: exact
  stated: '1'
  tolerance: 0
  status: differs
  reason: 'the linear array solution never reaches zeta = 1 exactly: the 7x7x7 FCC array fits zeta = 0.9946 over alpha in (0, 2] (pointwise 0.9954 at alpha = 0.1 to 0.9944 at alpha = 2), nu within 0.0018 of Eq. (4), a match to the eye in Fig. 3; 1 - zeta falls about as 1/n^2 and is 0.004 at n = 8; both fits: 0.9946 linearised (the verdicts''), 0.9946 least squares in nu; the cut zeta >= 0.995 (zeta rounding to 1.00 at the paper''s two decimals) is missed by 0.0004'
  reason_tex: 'the linear array solution never reaches $\zeta = 1$ exactly: the $7\times7\times7$ FCC array fits $\zeta = 0.9946$ over $\alpha \in (0, 2]$ (pointwise $0.9954$ at $\alpha = 0.1$ to $0.9944$ at $\alpha = 2$), $\nu$ within $0.0018$ of Eq. (4), a match to the eye in Fig. 3; $1 - \zeta$ falls about as $1/n^2$ and is $0.004$ at $n = 8$; both fits: $0.9946$ linearised (the verdicts''), $0.9946$ least squares in $\nu$; the cut $\zeta \ge 0.995$ ($\zeta$ rounding to $1.00$ at the paper''s two decimals) is missed by $0.0004$'
  notebook: notebooks/06-arrays.ipynb

- id: s21-fcc-array-min
  where: Section 2 (introduction); Section 2.1; Fig. 3 caption; Section 3
  statement: 7x7x7 (7 cells per edge) is the minimum FCC array for which DEM with unrestrained rotation matches the lone cell with rotation prohibited (Eq. (4), xi = 1)
  statement_tex: '$7\times7\times7$ (7 cells per edge) is the minimum FCC array for which DEM with unrestrained rotation matches the lone cell with rotation prohibited (Eq. (4), $\xi = 1$)'
  kind: count
  stated: 7
  tolerance: 0
  status: differs
  reason: 'with a match defined as zeta rounding to 1.00 (the two decimals the paper quotes), the first FCC array is 8x8x8 (zeta = 0.9959); 7x7x7 gives 0.9946 (max |nu - Eq. (4)| = 0.0018, 6x6x6 0.0025): zeta rises smoothly toward 1, so the minimum size is a threshold choice, and 7 is a fair visual reading'
  reason_tex: 'with a match defined as $\zeta$ rounding to $1.00$ (the two decimals the paper quotes), the first FCC array is $8\times8\times8$ ($\zeta = 0.9959$); $7\times7\times7$ gives $0.9946$ (largest $\lvert\nu - \nu_{\rm Eq.\,(4)}\rvert = 0.0018$, $6\times6\times6$: $0.0025$): $\zeta$ rises smoothly toward 1, so the minimum size is a threshold choice, and 7 is a fair visual reading'
  notebook: notebooks/06-arrays.ipynb

- id: fig5-bcc-zeta-9
  where: Fig. 5 caption; Section 3
  statement: '9x9x9 BCC array with unrestrained rotation: Eq. (6)* fits the DEM with zeta = 0.9'
  statement_tex: '$9\times9\times9$ BCC array with unrestrained rotation: Eq. (6)\* fits the DEM with $\zeta = 0.9$'
  kind: number
  stated: 0.9
  tolerance: 0.05
  status: reproduced
  reason: 'zeta = 0.8835 by the linearised fit of Eq. (6)* (1 - 2 nu = zeta alpha (1 + nu), least squares over alpha in (0, 2]), the fit every verdict uses; least squares in nu itself gives 0.8885: both round to the stated 0.9 within its tolerance'
  reason_tex: '$\zeta = 0.8835$ by the linearised fit of Eq. (6)\* ($1 - 2\nu = \zeta\alpha(1 + \nu)$, least squares over $\alpha \in (0, 2]$), the fit every verdict uses; least squares in $\nu$ itself gives $0.8885$: both round to the stated $0.9$ within its tolerance'
  notebook: notebooks/06-arrays.ipynb

- id: fig5-bcc-zeta-18
  where: Fig. 5 caption; Section 3
  statement: '18x18x18 BCC array with unrestrained rotation: Eq. (6)* fits the DEM with zeta = 0.98'
  statement_tex: '$18\times18\times18$ BCC array with unrestrained rotation: Eq. (6)\* fits the DEM with $\zeta = 0.98$'
  kind: number
  stated: 0.98
  tolerance: 0.005
  status: differs
  reason: 'the linear 18x18x18 BCC solution fits zeta = 0.964 over alpha in (0, 2] (0.973 over (0, 1]; pointwise 0.986 at alpha = 0.1 to 0.958 at alpha = 2), 0.016 below the stated 0.98 (tolerance 0.005); the text does not say how the DEM zeta was fitted or how large the strain was; the linear solution is the small-strain limit of those runs, and a fit over alpha <= 1 alone does not close the gap; both fits: 0.9640 linearised (the verdicts''), 0.9657 least squares in nu; neither reaches 0.975'
  reason_tex: 'the linear $18\times18\times18$ BCC solution fits $\zeta = 0.964$ over $\alpha \in (0, 2]$ ($0.973$ over $(0, 1]$; pointwise $0.986$ at $\alpha = 0.1$ to $0.958$ at $\alpha = 2$), $0.016$ below the stated $0.98$ (tolerance $0.005$); the text does not say how the DEM $\zeta$ was fitted or how large the strain was; the linear solution is the small-strain limit of those runs, and a fit over $\alpha \le 1$ alone does not close the gap; both fits: $0.9640$ linearised (the verdicts''), $0.9657$ least squares in $\nu$; neither reaches $0.975$'
  notebook: notebooks/06-arrays.ipynb

- id: fig5-bcc-zeta-27
  where: Fig. 5 caption (zeta ~ 1); Section 2.2; Section 3 (xi = 1)
  statement: '27x27x27 BCC array with unrestrained rotation: zeta = 1 (the caption says approximately 1)'
  statement_tex: '$27\times27\times27$ BCC array with unrestrained rotation: $\zeta = 1$ (the caption says approximately 1)'
  kind: exact
  stated: '1'
  tolerance: 0
  status: differs
  reason: 'the linear 27x27x27 BCC solution fits zeta = 0.983 over alpha in (0, 2] (0.987 over (0, 1]; pointwise 0.993 at alpha = 0.1 to 0.979 at alpha = 2): close to 1, as the caption''s ''approximately 1'' says, not equal; nu differs from Eq. (6) by 0.005 at alpha = 1 and 0.008 at alpha = 2; both fits: 0.9826 linearised (the verdicts''), 0.9834 least squares in nu; the cut zeta >= 0.995 for zeta = 1 is missed by 0.012'
  reason_tex: 'the linear $27\times27\times27$ BCC solution fits $\zeta = 0.983$ over $\alpha \in (0, 2]$ ($0.987$ over $(0, 1]$; pointwise $0.993$ at $\alpha = 0.1$ to $0.979$ at $\alpha = 2$): close to 1, as the caption''s ''approximately 1'' says, not equal; $\nu$ differs from Eq. (6) by $0.005$ at $\alpha = 1$ and $0.008$ at $\alpha = 2$; both fits: $0.9826$ linearised (the verdicts''), $0.9834$ least squares in $\nu$; the cut $\zeta \ge 0.995$ for $\zeta = 1$ is missed by $0.012$'
  notebook: notebooks/06-arrays.ipynb

- id: s22-bcc-array-min
  where: Section 2 (introduction); Section 2.2; Fig. 5 caption; Section 3
  statement: 27x27x27 (27 cells per edge) is the minimum BCC array for which DEM with unrestrained rotation approximately matches the lone cell with rotation prohibited (Eq. (6), xi = 1)
  statement_tex: '$27\times27\times27$ (27 cells per edge) is the minimum BCC array for which DEM with unrestrained rotation approximately matches the lone cell with rotation prohibited (Eq. (6), $\xi = 1$)'
  kind: count
  stated: 27
  tolerance: 0
  status: differs
  reason: 'no BCC array up to 27x27x27 reaches zeta >= 0.995 (zeta rounding to 1.00) in the linear solution: 27x27x27 gives 0.983, and 1 - zeta (0.117, 0.036, 0.017 at n = 9, 18, 27) extrapolates to 0.995 near n = 55; computed value 0 means none of the sizes 1-27'
  reason_tex: 'no BCC array up to $27\times27\times27$ reaches $\zeta \ge 0.995$ ($\zeta$ rounding to $1.00$) in the linear solution: $27\times27\times27$ gives $0.983$, and $1 - \zeta$ ($0.117$, $0.036$, $0.017$ at $n = 9, 18, 27$) extrapolates to $0.995$ near $n = 55$; computed value $0$ means none of the sizes 1 to 27'
  notebook: notebooks/06-arrays.ipynb

- id: s22-bcc-array-27-alpha
  where: Section 2.2
  statement: For the 27x27x27 BCC array the match with Eq. (6) is good for alpha <= 1.0 but diverges slightly for alpha > 1.0
  statement_tex: 'For the $27\times27\times27$ BCC array the match with Eq. (6) is good for $\alpha \le 1.0$ but diverges slightly for $\alpha > 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'tested as the paper says it, quantitatively: a good match at alpha <= 1 means the zeta of Eq. (6)* fitted there rounds to 1.00 (>= 0.995, the cut of every zeta = 1 claim), diverging above means the zeta fitted at 1 < alpha <= 2 is below both; our 27x27x27 array fits 0.987 at alpha <= 1 and 0.981 above: it is closer to Eq. (6) at small alpha (the deviation grows with alpha) but does not match at alpha <= 1, the same slow approach to zeta = 1 as fig5-bcc-zeta-27 (margins in chapter 6)'
  reason_tex: 'tested as the paper says it, quantitatively: a good match at $\alpha \le 1$ means the $\zeta$ of Eq. (6)\* fitted there rounds to $1.00$ ($\ge 0.995$, the cut of every $\zeta = 1$ claim), diverging above means the $\zeta$ fitted at $1 < \alpha \le 2$ is below both; our $27\times27\times27$ array fits $0.987$ at $\alpha \le 1$ and $0.981$ above: it is closer to Eq. (6) at small $\alpha$ (the deviation grows with $\alpha$) but does not match at $\alpha \le 1$, the same slow approach to $\zeta = 1$ as fig5-bcc-zeta-27 (margins in chapter 6)'
  notebook: notebooks/06-arrays.ipynb

- id: s22-bcc-more-cells
  where: Section 2.2; Section 3
  statement: Significantly more cells are needed to restrain particle rotation in a BCC array than in an FCC array
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): at each zeta of 0.9, 0.95 and 0.97 (the paper quotes zeta to two decimals) the first BCC array reaching it has more cells per edge than the first FCC one; zeta by the linearised fit; margins in chapter 6'
  reason_tex: 'criterion (ours): at each $\zeta$ of $0.9$, $0.95$ and $0.97$ (the paper quotes $\zeta$ to two decimals) the first BCC array reaching it has more cells per edge than the first FCC one; $\zeta$ by the linearised fit; margins in chapter 6'
  notebook: notebooks/06-arrays.ipynb

- id: s22-bcc-rot-nu
  where: 'Section 2.2 (and Section 3: the single BCC cell as the xi = 0 case)'
  statement: 'Lone BCC cell with rotation allowed, no boundary friction, loaded along the principal axes: nu = 0.5 regardless of alpha'
  statement_tex: 'Lone BCC cell with rotation allowed, no boundary friction, loaded along the principal axes: $\nu = 0.5$ regardless of $\alpha$'
  kind: exact
  stated: 1/2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: s22-bcc-no-tangential
  where: Section 2.2
  statement: For any deformation of a BCC cell with free rotation and no tangential boundary force there is no inter-particle tangential displacement, whatever K_t (moment equilibrium of the eight boundary spheres), i.e. an effective K_t of zero
  statement_tex: 'For any deformation of a BCC cell with free rotation and no tangential boundary force there is no inter-particle tangential displacement, whatever $K_t$ (moment equilibrium of the eight boundary spheres), i.e. an effective $K_t$ of zero'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: eq7-bcc-C1
  where: Section 2.2, Eq. (7)
  statement: 'BCC with rotation: C1 = (K_n + 2 xi K_t)/(2 sqrt(3) R)'
  statement_tex: 'BCC with rotation: $C_1 = \frac{K_n + 2\xi K_t}{2\sqrt3\,R}$'
  kind: exact
  stated: (K_n + 2*xi*K_t)/(2*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: 'checked at the xi read off F22 (0), not off F11, from which C1 itself is computed (there it would agree by construction); C2 and C3 at the xi of F11'
  reason_tex: 'checked at the $\xi$ read off $F_{22}$ ($0$), not off $F_{11}$, from which $C_1$ itself is computed (there it would agree by construction); $C_2$ and $C_3$ at the $\xi$ of $F_{11}$'
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: eq7-bcc-C2
  where: Section 2.2, Eq. (7)
  statement: 'BCC with rotation: C2 = (K_n - xi K_t)/(2 sqrt(3) R)'
  statement_tex: 'BCC with rotation: $C_2 = \frac{K_n - \xi K_t}{2\sqrt3\,R}$'
  kind: exact
  stated: (K_n - xi*K_t)/(2*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: 'checked at the xi read off F11 (0), a force C2 is not computed from'
  reason_tex: 'checked at the $\xi$ read off $F_{11}$ ($0$), a force $C_2$ is not computed from'
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: eq7-bcc-C3
  where: Section 2.2, Eq. (7)
  statement: 'BCC with rotation: C3 = (C1 + C2)/2 = (2 K_n + xi K_t)/(4 sqrt(3) R)'
  statement_tex: 'BCC with rotation: $C_3 = (C_1 + C_2)/2 = \frac{2K_n + \xi K_t}{4\sqrt3\,R}$'
  kind: exact
  stated: (2*K_n + xi*K_t)/(4*sqrt(3)*R)
  tolerance: 0
  status: reproduced
  reason: 'checked at the xi read off F11 (0); C3 comes from the shear modes'
  reason_tex: 'checked at the $\xi$ read off $F_{11}$ ($0$); $C_3$ comes from the shear modes'
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: eq7-bcc-xi
  where: Section 2.2 (after Eq. (7)); Section 3; Fig. 4 caption
  statement: For the lone BCC cell with unrestrained rotation, Eq. (7) holds with xi = 0
  statement_tex: 'For the lone BCC cell with unrestrained rotation, Eq. (7) holds with $\xi = 0$'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: s22-eq6star
  where: Section 2.2 (Eq. (6)*); Fig. 4 caption; Fig. 5 caption
  statement: 'Eq. (6)*: substituting Eq. (7) into nu = C2/(C1 + C2) gives Eq. (6) with alpha replaced by alpha* = xi alpha'
  statement_tex: 'Eq. (6)\*: substituting Eq. (7) into $\nu = C_2/(C_1 + C_2)$ gives Eq. (6) with $\alpha$ replaced by $\alpha^* = \xi\alpha$'
  kind: exact
  stated: (1 - alpha_star)/(2 + alpha_star)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/03-bcc-with-rotation.ipynb

- id: s23-sc-strain
  where: Section 2.3 (Fig. 6)
  statement: 'SC cell in pure shear with rotation allowed: shear strain 2 eps_xy = Delta/(2R), Delta the displacement of the top layer relative to the bottom'
  statement_tex: 'SC cell in pure shear with rotation allowed: shear strain $2\varepsilon_{xy} = \Delta/(2R)$, $\Delta$ the displacement of the top layer relative to the bottom'
  kind: exact
  stated: Delta/(2*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-stress-all
  where: Section 2.3 (Fig. 6)
  statement: 'All contacts active: sigma_xy = 4 K_t delta_t/(4R)^2, the top layer''s shear force over the area (4R)^2'
  statement_tex: 'All contacts active: $\sigma_{xy} = 4K_t\delta_t/(4R)^2$, the top layer''s shear force over the area $(4R)^2$'
  kind: exact
  stated: 4*K_t*delta_t/(4*R)**2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-delta-t
  where: Section 2.3 (Fig. 6)
  statement: 'Tangential relative displacement of the contacts across the shear plane: delta_t = Delta - 2 R theta (theta the rotation of each sphere)'
  statement_tex: 'Tangential relative displacement of the contacts across the shear plane: $\delta_t = \Delta - 2R\theta$ ($\theta$ the rotation of each sphere)'
  kind: exact
  stated: Delta - 2*R*theta
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-moment
  where: Section 2.3 (both Fig. 6 examples)
  statement: Particle moment balance K_t delta_t = K_t 2 R theta gives Delta = 2 delta_t
  statement_tex: 'Particle moment balance $K_t\delta_t = K_t\,2R\theta$ gives $\Delta = 2\delta_t$'
  kind: exact
  stated: 2*delta_t
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-C3-all
  where: Section 2.3; Fig. 6 caption; Section 3 (xi = 1.0)
  statement: 'All contacts active (symmetric contacts): C3 = sigma_xy/(2 eps_xy) = K_t/(4R), the no-rotation value of Eq. (3), i.e. xi = 1.0 in Eq. (8)'
  statement_tex: 'All contacts active (symmetric contacts): $C_3 = \sigma_{xy}/(2\varepsilon_{xy}) = K_t/(4R)$, the no-rotation value of Eq. (3), i.e. $\xi = 1.0$ in Eq. (8)'
  kind: exact
  stated: K_t/(4*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-stress-gap
  where: Section 2.3
  statement: 'One infinitesimal gap between the two visible bottom spheres (one contact with normal along x lost): sigma_xy = 2 K_t delta_t/(4R)^2'
  statement_tex: 'One infinitesimal gap between the two visible bottom spheres (one contact with normal along $x$ lost): $\sigma_{xy} = 2K_t\delta_t/(4R)^2$'
  kind: exact
  stated: 2*K_t*delta_t/(4*R)**2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-C3-gap
  where: Section 2.3; Fig. 6 caption; Section 3 (xi = 0.5)
  statement: 'With that single gap (asymmetric contacts): C3 = 0.5 K_t/(4R), half the no-rotation value, i.e. xi = 0.5 in Eq. (8)'
  statement_tex: 'With that single gap (asymmetric contacts): $C_3 = 0.5\,K_t/(4R)$, half the no-rotation value, i.e. $\xi = 0.5$ in Eq. (8)'
  kind: exact
  stated: (1/2)*K_t/(4*R)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: fig7-sc-C3
  where: Section 2.3; Fig. 7 caption; Section 3 (xi = 0)
  statement: 'No contacts with normal along x (Fig. 7): no resistance to shear, C3 = 0, i.e. xi = 0 in Eq. (8)'
  statement_tex: 'No contacts with normal along $x$ (Fig. 7): no resistance to shear, $C_3 = 0$, i.e. $\xi = 0$ in Eq. (8)'
  kind: exact
  stated: '0'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: eq8-sc-C3
  where: Section 2.3, Eq. (8)
  statement: 'SC with shearing mechanisms: C3 = xi K_t/(4R) (C1 = K_n/(2R), C2 = 0 unchanged)'
  statement_tex: 'SC with shearing mechanisms: $C_3 = \xi K_t/(4R)$ ($C_1 = K_n/(2R)$, $C_2 = 0$ unchanged)'
  kind: exact
  stated: xi*K_t/(4*R)
  tolerance: 0
  status: reproduced
  reason: 'C3 of the simple shear (the top layer''s force, one gap: K_t/(8R)) is checked at the xi of the other loading, the pure-shear energy of the material element with the same gap (1/2): at the xi of its own C3 it would agree by construction'
  reason_tex: '$C_3$ of the simple shear (the top layer''s force, one gap: $K_t/(8R)$) is checked at the $\xi$ of the other loading, the pure-shear energy of the material element with the same gap ($1/2$): at the $\xi$ of its own $C_3$ it would agree by construction'
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-sc-C1-unchanged
  where: Section 2.3 (after Eq. (8))
  statement: In all three SC shear examples the resistance to normal stress, and hence C1 = K_n/(2R), is the same
  statement_tex: 'In all three SC shear examples the resistance to normal stress, and hence $C_1 = K_n/(2R)$, is the same'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s23-xi-range
  where: Section 2.3 (after Eq. (8)); Section 3; Section 6
  statement: The internal parameter measuring shearing mechanisms lies in 0 <= xi <= 1
  statement_tex: 'The internal parameter measuring shearing mechanisms lies in $0 \le \xi \le 1$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s3-xi0-not-isotropic
  where: Section 3
  statement: The two xi = 0 illustrations (the SC cell of Fig. 7 and the lone BCC cell with rotation) are not isotropic
  statement_tex: 'The two $\xi = 0$ illustrations (the SC cell of Fig. 7 and the lone BCC cell with rotation) are not isotropic'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/04-sc-shear-mechanisms.ipynb

- id: s3-alpha-star
  where: Section 3 (first paragraph, transcribed as 'kappa*_t = xi alpha'; after Eq. (16)); Section 6; Figs. 2-5 captions
  statement: Using Eqs. (5), (7), (8) instead of (1)-(3), the only change in the Part I isotropic relations is alpha -> alpha* = xi alpha = K_t*/K_n
  statement_tex: 'Using Eqs. (5), (7), (8) instead of (1)-(3), the only change in the Part I isotropic relations is $\alpha \to \alpha^* = \xi\alpha = K_t^*/K_n$'
  kind: exact
  stated: xi*alpha
  tolerance: 0
  status: by construction
  reason: 'the book''s Eqs. (5), (7), (8) are Eqs. (1)-(3) with K_t replaced by xi K_t (homogenize.cubic_moduli_with_xi), so solving for the rotation-free alpha that gives the same moduli returns xi alpha by construction; what the cells contribute is checked by eq5-fcc-C1 ... eq8-sc-C3, s21-eq4star and s22-eq6star'
  reason_tex: 'the book''s Eqs. (5), (7), (8) are Eqs. (1)-(3) with $K_t$ replaced by $\xi K_t$ (`homogenize.cubic_moduli_with_xi`), so solving for the rotation-free $\alpha$ that gives the same moduli returns $\xi\alpha$ by construction; what the cells contribute is checked by eq5-fcc-C1 ... eq8-sc-C3, s21-eq4star and s22-eq6star'
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-xi-limits
  where: Section 3 (first paragraph); Section 6 (both garbled in the transcription, see READING-NOTES)
  statement: xi = 1 leaves K_t unaltered (alpha* = alpha); xi = 0, all contacts containing shearing mechanisms, removes it (alpha* = 0)
  statement_tex: '$\xi = 1$ leaves $K_t$ unaltered ($\alpha^* = \alpha$); $\xi = 0$, all contacts containing shearing mechanisms, removes it ($\alpha^* = 0$)'
  kind: claim
  stated: 'xi = 1: alpha_star = alpha; xi = 0: alpha_star = 0'
  tolerance: 0
  status: by construction
  reason: 'alpha* = xi alpha at xi = 1 and xi = 0, substituted into the alpha* of s3-alpha-star, which holds by construction of the code'
  reason_tex: '$\alpha^* = \xi\alpha$ at $\xi = 1$ and $\xi = 0$, substituted into the $\alpha^*$ of s3-alpha-star, which holds by construction of the code'
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq9-kappa
  where: Section 3, Eq. (9)
  statement: 'Voigt, Reuss and self-consistent, FCC, BCC and SC: bulk modulus kappa = beta D^2 K_n/9'
  statement_tex: 'Voigt, Reuss and self-consistent, FCC, BCC and SC: bulk modulus $\kappa = \beta D^2 K_n/9$'
  kind: exact
  stated: beta*D**2*K_n/9
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-kappa-indep-xi
  where: Section 3 (after Eq. (9)); Section 4 (comparison with Jenkins et al. 2005)
  statement: K_n and the bulk modulus of Eq. (9) are unaffected by xi (rotations and gaps do not change normal contact forces), so beta still counts the 'missing' contacts
  statement_tex: '$K_n$ and the bulk modulus of Eq. (9) are unaffected by $\xi$ (rotations and gaps do not change normal contact forces), so $\beta$ still counts the ''missing'' contacts'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq10-voigt-nu
  where: Section 3, Eq. (10)
  statement: 'Voigt, FCC/BCC/SC: nu = (1 - alpha*)/(4 + alpha*)'
  statement_tex: 'Voigt, FCC/BCC/SC: $\nu = \frac{1 - \alpha^*}{4 + \alpha^*}$'
  kind: exact
  stated: (1 - alpha_star)/(4 + alpha_star)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq11-reuss-fcc
  where: Section 3, Eq. (11)
  statement: 'Reuss, FCC: nu = (3 + 2 alpha* - 5 alpha*^2)/(11 + 24 alpha* + 5 alpha*^2)'
  statement_tex: 'Reuss, FCC: $\nu = \frac{3 + 2\alpha^* - 5\alpha^{*2}}{11 + 24\alpha^* + 5\alpha^{*2}}$'
  kind: exact
  stated: (3 + 2*alpha_star - 5*alpha_star**2)/(11 + 24*alpha_star + 5*alpha_star**2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq12-reuss-bcc
  where: Section 3, Eq. (12)
  statement: 'Reuss, BCC: nu = (4 + alpha* - 5 alpha*^2)/(8 + 32 alpha* + 5 alpha*^2)'
  statement_tex: 'Reuss, BCC: $\nu = \frac{4 + \alpha^* - 5\alpha^{*2}}{8 + 32\alpha^* + 5\alpha^{*2}}$'
  kind: exact
  stated: (4 + alpha_star - 5*alpha_star**2)/(8 + 32*alpha_star + 5*alpha_star**2)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq13-reuss-sc
  where: Section 3, Eq. (13)
  statement: 'Reuss, SC: nu = (1 - alpha*)/(2 + 3 alpha*)'
  statement_tex: 'Reuss, SC: $\nu = \frac{1 - \alpha^*}{2 + 3\alpha^*}$'
  kind: exact
  stated: (1 - alpha_star)/(2 + 3*alpha_star)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq14-sc-fcc
  where: Section 3, Eq. (14)
  statement: 'Self-consistent, FCC: alpha* = (2 + 5nu - 5nu^2 - 8nu^3 - sqrt(36 - 144nu + 88nu^2 + 280nu^3 - 291nu^4 - 134nu^5 + 169nu^6))/(-4 - 3nu + 6nu^2 + 5nu^3)'
  statement_tex: 'Self-consistent, FCC: Eq. (14) gives $\alpha^*$ as a function of $\nu$ (the stated value below is the formula)'
  kind: exact
  stated: (2 + 5*nu - 5*nu**2 - 8*nu**3 - sqrt(36 - 144*nu + 88*nu**2 + 280*nu**3 - 291*nu**4 - 134*nu**5 + 169*nu**6))/(-4 - 3*nu + 6*nu**2 + 5*nu**3)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq15-sc-bcc
  where: Section 3, Eq. (15); Fig. 8 caption; Fig. 11 caption
  statement: 'Self-consistent, BCC: alpha* = (11 + 30nu - 27nu^2 - 46nu^3 - 3 sqrt(81 - 228nu + 202nu^2 + 352nu^3 - 735nu^4 - 92nu^5 + 484nu^6))/(4(-4 - 3nu + 6nu^2 + 5nu^3))'
  statement_tex: 'Self-consistent, BCC: Eq. (15) gives $\alpha^*$ as a function of $\nu$ (the stated value below is the formula)'
  kind: exact
  stated: (11 + 30*nu - 27*nu**2 - 46*nu**3 - 3*sqrt(81 - 228*nu + 202*nu**2 + 352*nu**3 - 735*nu**4 - 92*nu**5 + 484*nu**6))/(4*(-4 - 3*nu + 6*nu**2 + 5*nu**3))
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: eq16-sc-sc
  where: Section 3, Eq. (16); Fig. 8 caption
  statement: 'Self-consistent, SC: alpha* = (1 - 2nu)^2 (3 - nu)/((1 + nu)^2 (3 - 4nu))'
  statement_tex: 'Self-consistent, SC: $\alpha^* = \frac{(1 - 2\nu)^2(3 - \nu)}{(1 + \nu)^2(3 - 4\nu)}$'
  kind: exact
  stated: (1 - 2*nu)**2*(3 - nu)/((1 + nu)**2*(3 - 4*nu))
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-xi0-nu-half
  where: Section 3 (discussion of xi = 0), Eqs. (12), (13) and (16)
  statement: With xi = 0, Eqs. (12), (13) and (16) each predict nu = 0.5 for all values of alpha (the material acts effectively as a fluid)
  statement_tex: 'With $\xi = 0$, Eqs. (12), (13) and (16) each predict $\nu = 0.5$ for all values of $\alpha$ (the material acts effectively as a fluid)'
  kind: exact
  stated: 1/2
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-xi-lt1-raises-nu
  where: Section 3
  statement: Local mechanisms (xi < 1, e.g. buckling force chains) increase Poisson's ratio relative to xi = 1, as predicted by Eqs. (10)-(16)
  statement_tex: 'Local mechanisms ($\xi < 1$, e.g. buckling force chains) increase Poisson''s ratio relative to $\xi = 1$, as predicted by Eqs. (10)-(16)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-xi-not-beta-only
  where: Section 3; Section 5 (before Eq. (20))
  statement: xi cannot depend exclusively on beta or on the average coordination number n_c, since beta (Eq. (9)) is unaffected by xi
  statement_tex: '$\xi$ cannot depend exclusively on $\beta$ or on the average coordination number $n_c$, since $\beta$ (Eq. (9)) is unaffected by $\xi$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s4-xi1-nu0-alpha1
  where: Section 4 (twice); Section 6
  statement: The Part I relations (Eqs. (10)-(16) with xi = 1) predict nu = 0 when alpha = 1.0
  statement_tex: 'The Part I relations (Eqs. (10)-(16) with $\xi = 1$) predict $\nu = 0$ when $\alpha = 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s4-xi-lt1-nu-pos
  where: Section 4
  statement: Eqs. (10), (13), (15) and (16) with xi < 1 capture a Poisson's ratio strictly greater than zero at alpha = 1.0
  statement_tex: 'Eqs. (10), (13), (15) and (16) with $\xi < 1$ capture a Poisson''s ratio strictly greater than zero at $\alpha = 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/05-isotropic-homogenization.ipynb

- id: s3-suiker-voigt
  where: Section 3
  statement: Suiker and de Borst (2005) rederive the Voigt relation Eq. (10) with xi = 1 (without the internal parameter)
  statement_tex: 'Suiker and de Borst (2005) rederive the Voigt relation Eq. (10) with $\xi = 1$ (without the internal parameter)'
  kind: claim
  stated: true
  tolerance: 0
  status: not reproducible here
  reason: 'Suiker and de Borst''s (2005) strain-gradient micro-polar models and their two-dimensional hexagonal lattice are not in the book: it shows only that the uniform-strain hypothesis over isotropic contacts gives Eq. (10) with xi = 1 (s5-walton-eq10), not that their classical-order relations are that equation'
  reason_tex: 'Suiker and de Borst''s (2005) strain-gradient micro-polar models and their two-dimensional hexagonal lattice are not in the book: it shows only that the uniform-strain hypothesis over isotropic contacts gives Eq. (10) with $\xi = 1$ (s5-walton-eq10), not that their classical-order relations are that equation'
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s4-chang-nu0
  where: Section 4 (twice); Section 6
  statement: Chang et al. (1995), for isotropic and general anisotropic materials under both kinematic and static hypotheses, predict nu = 0 at alpha = 1.0
  statement_tex: 'Chang et al. (1995), for isotropic and general anisotropic materials under both kinematic and static hypotheses, predict $\nu = 0$ at $\alpha = 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s4-jenkins-70
  where: Section 4
  statement: 'Jenkins et al. (2005), DEM with 10 000 spheres of two radii in equal numbers: local strain relaxation lowers the predicted shear modulus (Part I Eq. (24), i.e. Eqs. (9)-(10) with xi = 1) by up to 70 percent'
  statement_tex: 'Jenkins et al. (2005), DEM with 10 000 spheres of two radii in equal numbers: local strain relaxation lowers the predicted shear modulus (Part I Eq. (24), i.e. Eqs. (9)-(10) with $\xi = 1$) by up to 70 percent'
  kind: number
  stated: 70.0
  tolerance: 0.5
  status: not reproducible here
  reason: the reduction is measured on Jenkins et al.'s (2005) own DEM packings, which the book does not have; for comparison, the Voigt G of Eqs. (9)-(10) falls only by the factor (2 + 3 xi alpha)/(2 + 3 alpha) as xi drops, at most 60 percent at alpha = 1 and not at all for frictionless contacts (alpha = 0)
  reason_tex: 'the reduction is measured on Jenkins et al.''s (2005) own DEM packings, which the book does not have; for comparison, the Voigt $G$ of Eqs. (9)-(10) falls only by the factor $(2 + 3\xi\alpha)/(2 + 3\alpha)$ as $\xi$ drops, at most 60 percent at $\alpha = 1$ and not at all for frictionless contacts ($\alpha = 0$)'
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-hm-alpha
  where: Section 5 (Part I Eq. (8))
  statement: Hertz-Mindlin contact gives alpha = 2(1 - nu_s)/(2 - nu_s), nu_s the Poisson's ratio of the grain material
  statement_tex: 'Hertz-Mindlin contact gives $\alpha = \frac{2(1 - \nu_s)}{2 - \nu_s}$, $\nu_s$ the Poisson''s ratio of the grain material'
  kind: exact
  stated: 2*(1 - nu_s)/(2 - nu_s)
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-hm-alpha-min
  where: Section 5; Fig. 10 caption
  statement: Hertz-Mindlin lower bound alpha >= 2/3 (at nu_s = 1/2), for both -1 <= nu_s <= 1/2 and 0 <= nu_s <= 1/2
  statement_tex: 'Hertz-Mindlin lower bound $\alpha \ge 2/3$ (at $\nu_s = 1/2$), for both $-1 \le \nu_s \le 1/2$ and $0 \le \nu_s \le 1/2$'
  kind: exact
  stated: 2/3
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-hm-alpha-max-stable
  where: Section 5; Fig. 10 caption
  statement: 'Stable elastic grains (-1 <= nu_s <= 1/2): Hertz-Mindlin alpha <= 4/3 (at nu_s = -1)'
  statement_tex: 'Stable elastic grains ($-1 \le \nu_s \le 1/2$): Hertz-Mindlin $\alpha \le 4/3$ (at $\nu_s = -1$)'
  kind: exact
  stated: 4/3
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-hm-alpha-max-nonneg
  where: Section 5 (first paragraph, the repeated clause as corrected in READING-NOTES; the transcription prints 4/3); Section 5 ('between 2/3 and 1')
  statement: 'Grains with 0 <= nu_s <= 1/2: Hertz-Mindlin alpha <= 1 (at nu_s = 0), so 2/3 <= alpha <= 1'
  statement_tex: 'Grains with $0 \le \nu_s \le 1/2$: Hertz-Mindlin $\alpha \le 1$ (at $\nu_s = 0$), so $2/3 \le \alpha \le 1$'
  kind: exact
  stated: '1'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-quartz-alpha
  where: Section 5; Fig. 10 caption (quartz sand)
  statement: For grains with nu_s ~ 0.3 (such as quartz), Hertz-Mindlin contact gives alpha ~ 0.8
  statement_tex: 'For grains with $\nu_s \approx 0.3$ (such as quartz), Hertz-Mindlin contact gives $\alpha \approx 0.8$'
  kind: number
  stated: 0.8
  tolerance: 0.05
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-glass-alpha
  where: Section 5; Fig. 10 caption; Section 6
  statement: For glass beads nu_s ~ 0.2 and Hertz-Mindlin contact gives alpha ~ 0.9
  statement_tex: 'For glass beads $\nu_s \approx 0.2$ and Hertz-Mindlin contact gives $\alpha \approx 0.9$'
  kind: number
  stated: 0.9
  tolerance: 0.05
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-glass-xi1-nu
  where: Section 5
  statement: 'At alpha ~ 0.9 the Voigt (10), Reuss (13) and self-consistent (15), (16) equations with xi = 1 all predict nu ~ 0.02: the highest of the four'
  statement_tex: 'At $\alpha \approx 0.9$ the Voigt (10), Reuss (13) and self-consistent (15), (16) equations with $\xi = 1$ all predict $\nu \approx 0.02$: the highest of the four'
  kind: number
  stated: 0.02
  tolerance: 0.005
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-glass-xi1-nu-lo
  where: Section 5
  statement: 'At alpha ~ 0.9 the Voigt (10), Reuss (13) and self-consistent (15), (16) equations with xi = 1 all predict nu ~ 0.02: the lowest of the four'
  statement_tex: 'At $\alpha \approx 0.9$ the Voigt (10), Reuss (13) and self-consistent (15), (16) equations with $\xi = 1$ all predict $\nu \approx 0.02$: the lowest of the four'
  kind: number
  stated: 0.02
  tolerance: 0.005
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-glass-exp-nu
  where: Section 5 (twice)
  statement: 'Bachrach et al. (2000): measured Poisson''s ratio of a random packing of spherical glass beads nu ~ 0.15'
  statement_tex: 'Bachrach et al. (2000): measured Poisson''s ratio of a random packing of spherical glass beads $\nu \approx 0.15$'
  kind: number
  stated: 0.15
  tolerance: 0.005
  status: not reproducible here
  reason: an experimental value quoted from Bachrach et al. (2000), for which the book has no data; it is used as given, as the comparison side of s5-seven-times and s5-xi-fit-glass and as the glass-bead point of Fig. 10
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-seven-times
  where: Section 5
  statement: The measured 0.15 is over seven times larger than each of the xi = 1 predictions (~0.02) of Eqs. (10), (13), (15), (16) at alpha ~ 0.9
  statement_tex: 'The measured $0.15$ is over seven times larger than each of the $\xi = 1$ predictions ($\approx 0.02$) of Eqs. (10), (13), (15), (16) at $\alpha \approx 0.9$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-xi055-nu-lo
  where: Section 5
  statement: With xi = 0.55 at alpha ~ 0.9, the lowest of the Eqs. (10), (13), (15), (16) predictions is nu ~ 0.11
  statement_tex: 'With $\xi = 0.55$ at $\alpha \approx 0.9$, the lowest of the Eqs. (10), (13), (15), (16) predictions is $\nu \approx 0.11$'
  kind: number
  stated: 0.11
  tolerance: 0.005
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-xi055-nu-hi
  where: Section 5
  statement: With xi = 0.55 at alpha ~ 0.9, the highest of the Eqs. (10), (13), (15), (16) predictions is nu ~ 0.14, much closer to the glass-bead measurement
  statement_tex: 'With $\xi = 0.55$ at $\alpha \approx 0.9$, the highest of the Eqs. (10), (13), (15), (16) predictions is $\nu \approx 0.14$, much closer to the glass-bead measurement'
  kind: number
  stated: 0.14
  tolerance: 0.005
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-xi-fit-glass
  where: Section 5
  statement: By adjusting xi any of the modified curves (10), (13), (15), (16) can be made to pass through the single glass-bead point
  statement_tex: 'By adjusting $\xi$ any of the modified curves (10), (13), (15), (16) can be made to pass through the single glass-bead point'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-quartz-sand-lo
  where: Section 5; Fig. 10 caption
  statement: 'Measured Poisson''s ratio of quartz sand typically lies in 0.1 < nu < 0.2 (Mitchell and Soga 2005): lower end 0.1'
  statement_tex: 'Measured Poisson''s ratio of quartz sand typically lies in $0.1 < \nu < 0.2$ (Mitchell and Soga 2005): lower end $0.1$'
  kind: number
  stated: 0.1
  tolerance: 0.05
  status: not reproducible here
  reason: an experimental range quoted from Mitchell and Soga (2005), for which the book has no data; it is drawn as given in Fig. 10
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-quartz-sand-hi
  where: Section 5; Fig. 10 caption
  statement: 'Measured Poisson''s ratio of quartz sand typically lies in 0.1 < nu < 0.2 (Mitchell and Soga 2005): upper end 0.2'
  statement_tex: 'Measured Poisson''s ratio of quartz sand typically lies in $0.1 < \nu < 0.2$ (Mitchell and Soga 2005): upper end $0.2$'
  kind: number
  stated: 0.2
  tolerance: 0.05
  status: not reproducible here
  reason: an experimental range quoted from Mitchell and Soga (2005), for which the book has no data; it is drawn as given in Fig. 10
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-walton-eq10
  where: Section 5; Section 6
  statement: Walton's (1987) prediction is identical to Eq. (10) with xi = 1
  statement_tex: 'Walton''s (1987) prediction is identical to Eq. (10) with $\xi = 1$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-cambou-voigt
  where: Section 5
  statement: Cambou et al. (1995) rederive Part I Eq. (24), i.e. Eq. (10) with xi = 1, under the Voigt hypothesis
  statement_tex: 'Cambou et al. (1995) rederive Part I Eq. (24), i.e. Eq. (10) with $\xi = 1$, under the Voigt hypothesis'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-cambou-devfrac-mu1
  where: Section 5
  statement: 'Cambou''s mu sets the fraction of deviatoric stress carried by the normal contact-force components: 2/5 for mu = 1'
  statement_tex: 'Cambou''s $\mu$ sets the fraction of deviatoric stress carried by the normal contact-force components: $2/5$ for $\mu = 1$'
  kind: exact
  stated: 2/5
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-cambou-devfrac-mu0
  where: Section 5
  statement: Cambou's mu gives a deviatoric fraction carried by the normal contact-force components of 1 for mu = 0 (none carried by the tangential components)
  statement_tex: 'Cambou''s $\mu$ gives a deviatoric fraction carried by the normal contact-force components of $1$ for $\mu = 0$ (none carried by the tangential components)'
  kind: exact
  stated: '1'
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: eq17-cambou-force
  where: Section 5, Eq. (17)
  statement: Eq. (17), f_i = mu sigma_ij n_j + (1 - mu)/2 [5 n_j sigma_jk n_k - sigma_jj] n_i (Delyon et al. 1990), is linear in sigma and isotropic in n, and is the representation-theorem form a sigma n + (b n.sigma.n + c tr sigma) n whose orientation average <f n> equals that of f = sigma n for every sigma, with a = mu its one free parameter
  statement_tex: 'Eq. (17), $f_i = \mu\sigma_{ij}n_j + \frac{1 - \mu}{2}\left[5n_j\sigma_{jk}n_k - \sigma_{jj}\right]n_i$ (Delyon et al. 1990), is linear in $\boldsymbol\sigma$ and isotropic in $\mathbf n$, and is the representation-theorem form $a\boldsymbol\sigma\mathbf n + (b\,\mathbf n\cdot\boldsymbol\sigma\mathbf n + c\operatorname{tr}\boldsymbol\sigma)\,\mathbf n$ whose orientation average $\langle\mathbf f\mathbf n\rangle$ equals that of $\mathbf f = \boldsymbol\sigma\mathbf n$ for every $\boldsymbol\sigma$, with $a = \mu$ its one free parameter'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: eq18-equilibrium
  where: Section 5, Eq. (18)
  statement: 'Static equilibrium, Eq. (18): sigma_ij = beta D times the integral of f_i n_j over the unit sphere (d Omega = sin(theta) d phi d theta d psi), i.e. beta D <f n> = c sigma with c = 1 for the Eq. (17) forces'
  statement_tex: 'Static equilibrium, Eq. (18): $\sigma_{ij} = \beta D\int_\Omega f_i n_j\,d\Omega$ over the unit sphere ($d\Omega = \sin\theta\,d\phi\,d\theta\,d\psi$), i.e. $\beta D\langle\mathbf f\mathbf n\rangle = c\,\boldsymbol\sigma$ with $c = 1$ for the Eq. (17) forces'
  kind: exact
  stated: '1'
  tolerance: 0
  status: differs
  reason: 'with the printed Eq. (17) forces, beta D <f_i n_j> = (beta D/3) sigma_ij for every mu (orientation measure of total 1; 4 pi beta D/3 with sin(theta) d theta d phi): Eq. (17) has the units of stress, so the forces need a factor 3/(beta D) for Eq. (18) to hold, a constant lost in print or transcription that leaves the ratio nu of Eq. (19) unchanged'
  reason_tex: 'with the printed Eq. (17) forces, $\beta D\langle f_i n_j\rangle = (\beta D/3)\,\sigma_{ij}$ for every $\mu$ (orientation measure of total 1; $4\pi\beta D/3$ with $\sin\theta\,d\theta\,d\phi$): Eq. (17) has the units of stress, so the forces need a factor $3/(\beta D)$ for Eq. (18) to hold, a constant lost in print or transcription that leaves the ratio $\nu$ of Eq. (19) unchanged'
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: eq19-cambou-nu
  where: Section 5, Eq. (19); Fig. 11 caption
  statement: 'Cambou et al. (1995) static localization: nu = (2 mu^2 + alpha(5 - 10 mu + 3 mu^2))/(4 mu^2 + alpha(20 - 20 mu + 6 mu^2))'
  statement_tex: 'Cambou et al. (1995) static localization: $\nu = \frac{2\mu^2 + \alpha(5 - 10\mu + 3\mu^2)}{4\mu^2 + \alpha(20 - 20\mu + 6\mu^2)}$'
  kind: exact
  stated: (2*mu**2 + alpha*(5 - 10*mu + 3*mu**2))/(4*mu**2 + alpha*(20 - 20*mu + 6*mu**2))
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-cambou-mu1-eq13
  where: Section 5
  statement: With mu = 1, Eq. (19) is identical to Eq. (13) with xi = 1, which is also the Chang et al. (1995) static-hypothesis relation
  statement_tex: 'With $\mu = 1$, Eq. (19) is identical to Eq. (13) with $\xi = 1$, which is also the Chang et al. (1995) static-hypothesis relation'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s5-cambou-mu-lt1
  where: Section 5
  statement: For mu < 1, Eq. (19) predicts nu strictly greater than zero at alpha = 1.0
  statement_tex: 'For $\mu < 1$, Eq. (19) predicts $\nu$ strictly greater than zero at $\alpha = 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/11-literature-and-experiments.ipynb

- id: s4-spheres-small
  where: Section 4; Section 5 (Fig. 12 discussion)
  statement: Specimens 1, 2 and 3 each contain 3430 randomly packed uniform spheres
  kind: count
  stated: 3430
  tolerance: 0
  status: by construction
  reason: 'our six specimens are built at the paper''s sizes (derivations.packing grows 3430 and 29 660 spheres because the paper states them): counting their spheres returns the number we put in; chapter 9 shows the count read from the stored files'
  notebook: notebooks/09-random-packings.ipynb

- id: s4-spheres-large
  where: Section 4; Section 5 (Fig. 12 discussion)
  statement: Specimens 4, 5 and 6 each contain 29 660 randomly packed uniform spheres
  kind: count
  stated: 29660
  tolerance: 0
  status: by construction
  reason: 'our specimens are built at the paper''s sizes (derivations.packing grows 29 660 spheres because the paper states it): counting their spheres returns the number we put in; chapter 9 shows the count read from the stored files'
  notebook: notebooks/09-random-packings.ipynb

- id: s4-specimens
  where: Section 4; Fig. 8 caption; Fig. 12 caption; Section 6
  statement: Six DEM specimens of randomly packed uniform spheres are reported
  kind: count
  stated: 6
  tolerance: 0
  status: by construction
  reason: 'we built six box specimens because the paper reports six (measurements.SIX): counting them returns the number we chose; chapter 10 shows the count'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec1
  where: Section 4 (three times); Fig. 8 caption
  statement: 'Fitted internal parameter for Specimen 1 (curves of Eqs. (10), (13), (15), (16)): xi = 0.75'
  statement_tex: 'Fitted internal parameter for Specimen 1 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.75$'
  kind: number
  stated: 0.75
  tolerance: 0.005
  status: not reproducible here
  reason: 'the paper''s Specimen 1 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[0] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 1 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[0]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec2
  where: Section 4 (three times); Fig. 8 caption
  statement: 'Fitted internal parameter for Specimen 2 (curves of Eqs. (10), (13), (15), (16)): xi = 0.6'
  statement_tex: 'Fitted internal parameter for Specimen 2 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.6$'
  kind: number
  stated: 0.6
  tolerance: 0.05
  status: not reproducible here
  reason: 'the paper''s Specimen 2 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[1] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 2 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[1]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec3
  where: Section 4 (three times); Fig. 8 caption; Section 5; Fig. 10 caption; Fig. 11 caption
  statement: 'Fitted internal parameter for Specimen 3 (curves of Eqs. (10), (13), (15), (16)): xi = 0.55'
  statement_tex: 'Fitted internal parameter for Specimen 3 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.55$'
  kind: number
  stated: 0.55
  tolerance: 0.005
  status: not reproducible here
  reason: 'the paper''s Specimen 3 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[2] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 3 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[2]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec4
  where: Section 4 (three times); Fig. 8 caption
  statement: 'Fitted internal parameter for Specimen 4 (curves of Eqs. (10), (13), (15), (16)): xi = 0.85'
  statement_tex: 'Fitted internal parameter for Specimen 4 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.85$'
  kind: number
  stated: 0.85
  tolerance: 0.005
  status: not reproducible here
  reason: 'the paper''s Specimen 4 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[3] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 4 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[3]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec5
  where: Section 4 (three times); Fig. 8 caption
  statement: 'Fitted internal parameter for Specimen 5 (curves of Eqs. (10), (13), (15), (16)): xi = 0.8'
  statement_tex: 'Fitted internal parameter for Specimen 5 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.8$'
  kind: number
  stated: 0.8
  tolerance: 0.05
  status: not reproducible here
  reason: 'the paper''s Specimen 5 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[4] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 5 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[4]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-xi-spec6
  where: Section 4 (three times); Fig. 8 caption
  statement: 'Fitted internal parameter for Specimen 6 (curves of Eqs. (10), (13), (15), (16)): xi = 0.75'
  statement_tex: 'Fitted internal parameter for Specimen 6 (curves of Eqs. (10), (13), (15), (16)): $\xi = 0.75$'
  kind: number
  stated: 0.75
  tolerance: 0.005
  status: not reproducible here
  reason: 'the paper''s Specimen 6 is not available; chapter 10 prints beside it the Eq. (15) xi of our stand-in (measurements.SIX[5] at g = 0.02), for comparison only: a different packing, so no agreement is expected'
  reason_tex: 'the paper''s Specimen 6 is not available; chapter 10 prints beside it the Eq. (15) $\xi$ of our stand-in (`measurements.SIX[5]` at $g = 0.02$), for comparison only: a different packing, so no agreement is expected'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-eq15-best
  where: Abstract; Section 1; Section 4 (twice); Fig. 8 caption; Section 6
  statement: The self-consistent BCC relation Eq. (15), with the fitted xi, agrees with the DEM data better than any other theoretical prediction considered
  statement_tex: 'The self-consistent BCC relation Eq. (15), with the fitted $\xi$, agrees with the DEM data better than any other theoretical prediction considered'
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'on our six specimens (g = 0.02) the Voigt curve, Eq. (10), with its fitted xi follows the linear response more closely than Eq. (15); Eq. (15) fits best only on the specimens nearest jamming (g <= 0.01): which curve fits best depends on how far a packing is compressed past jamming (chapter 10''s table of every specimen). The paper''s own specimens are not available'
  reason_tex: 'on our six specimens ($g = 0.02$) the Voigt curve, Eq. (10), with its fitted $\xi$ follows the linear response more closely than Eq. (15); Eq. (15) fits best only on the specimens nearest jamming ($g \le 0.01$): which curve fits best depends on how far a packing is compressed past jamming (chapter 10''s table of every specimen). The paper''s own specimens are not available'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-nu-pos-alpha1
  where: Section 4; Section 6
  statement: With rotation unrestrained, nu at alpha = 1.0 is strictly and significantly greater than zero in all six specimens, above Walton (1987) and Chang et al. (1995)
  statement_tex: 'With rotation unrestrained, $\nu$ at $\alpha = 1.0$ is strictly and significantly greater than zero in all six specimens, above Walton (1987) and Chang et al. (1995)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-discrepancy-grows
  where: Section 4
  statement: The discrepancy between the xi = 1 predictions and the DEM nu (rotation allowed) increases as alpha increases
  statement_tex: 'The discrepancy between the $\xi = 1$ predictions and the DEM $\nu$ (rotation allowed) increases as $\alpha$ increases'
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'on our specimens the gap between the measured nu and the xi = 1 curves grows with alpha for Eqs. (13), (15) and (16), but not for the Voigt curve (10), where it first shrinks at small alpha: our frictionless limit nu(alpha -> 0) lies above Voigt''s 1/4, a gap that rotation does not cause. The part of nu due to rotation (rotation free minus prohibited) grows with alpha on every specimen'
  reason_tex: 'on our specimens the gap between the measured $\nu$ and the $\xi = 1$ curves grows with $\alpha$ for Eqs. (13), (15) and (16), but not for the Voigt curve (10), where it first shrinks at small $\alpha$: our frictionless limit $\nu(\alpha \to 0)$ lies above Voigt''s $1/4$, a gap that rotation does not cause. The part of $\nu$ due to rotation (rotation free minus prohibited) grows with $\alpha$ on every specimen'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-nu1-nu2
  where: Section 4
  statement: The two measured Poisson's ratios nu_1 and nu_2 (Part I Eq. (44)) lie roughly on top of one another in most figures (a rough anisotropy measure)
  statement_tex: 'The two measured Poisson''s ratios $\nu_1$ and $\nu_2$ (Part I Eq. (44)) lie roughly on top of one another in most figures (a rough anisotropy measure)'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''roughly on top of one another'' is |nu_1 - nu_2| <= 0.02 (the width of Fig. 8''s markers) at every alpha on over half of the six specimens; the margin is computed in chapter 10'
  reason_tex: 'criterion (ours): ''roughly on top of one another'' is $\lvert\nu_1 - \nu_2\rvert \le 0.02$ (the width of Fig. 8''s markers) at every $\alpha$ on over half of the six specimens; the margin is computed in chapter 10'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-noslip
  where: Section 4; Section 5; Section 6
  statement: No inter-particle slip (zero friction work) occurred in the random-specimen DEM simulations, with or without particle rotation
  kind: claim
  stated: true
  tolerance: 0
  status: not reproducible here
  reason: 'a statement about the friction work of the paper''s dynamic DEM runs, which a linear response cannot repeat (it cannot slip); chapter 10 computes instead the strain up to which each of our specimens stays slip-free with a friction coefficient of 0.5: zero for the jammed specimens (their contacts carry no force), positive for every compressed one'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec1
  where: Section 4
  statement: 'Specimen 1 at alpha = 1.0: <Omega>_max/<Omega>_avg = 10.3 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 1 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 10.3$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 10.3
  tolerance: 0.05
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 1 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[0] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 1 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[0]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec2
  where: Section 4
  statement: 'Specimen 2 at alpha = 1.0: <Omega>_max/<Omega>_avg = 8.37 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 2 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 8.37$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 8.37
  tolerance: 0.005
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 2 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[1] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 2 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[1]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec3
  where: Section 4
  statement: 'Specimen 3 at alpha = 1.0: <Omega>_max/<Omega>_avg = 9.31 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 3 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 9.31$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 9.31
  tolerance: 0.005
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 3 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[2] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 3 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[2]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec4
  where: Section 4
  statement: 'Specimen 4 at alpha = 1.0: <Omega>_max/<Omega>_avg = 32.9 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 4 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 32.9$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 32.9
  tolerance: 0.05
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 4 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[3] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 4 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[3]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec5
  where: Section 4
  statement: 'Specimen 5 at alpha = 1.0: <Omega>_max/<Omega>_avg = 70.0 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 5 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 70.0$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 70.0
  tolerance: 0.05
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 5 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[4] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 5 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[4]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-spec6
  where: Section 4
  statement: 'Specimen 6 at alpha = 1.0: <Omega>_max/<Omega>_avg = 36.4 (rms time averages of the angular-velocity magnitude)'
  statement_tex: 'Specimen 6 at $\alpha = 1.0$: $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg} = 36.4$ (rms time averages of the angular-velocity magnitude)'
  kind: number
  stated: 36.4
  tolerance: 0.05
  status: not reproducible here
  reason: 'a property of the paper''s Specimen 6 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (measurements.SIX[5] at g = 0.02, quasi-static, z load, alpha = 1), for comparison only'
  reason_tex: 'a property of the paper''s Specimen 6 and of its dynamic runs (time-averaged angular speeds); chapter 10 prints beside it the ratio max / rms of the particle rotations of our stand-in (`measurements.SIX[5]` at $g = 0.02$, quasi-static, $z$ load, $\alpha = 1$), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-gt10
  where: Section 4
  statement: In some specimens particles reached angular velocities over 10 times the average angular velocity
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s4-omega-no-corr
  where: Section 4
  statement: There is no correlation between <Omega>_max/<Omega>_avg and the internal parameter xi
  statement_tex: 'There is no correlation between $\langle\Omega\rangle_{\max}/\langle\Omega\rangle_{\rm avg}$ and the internal parameter $\xi$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): within each size the two-sided p-value of Pearson''s r (rotation ratio against xi) exceeds 0.05, the conventional level; the margin is computed in chapter 10'
  reason_tex: 'criterion (ours): within each size the two-sided $p$-value of Pearson''s $r$ (rotation ratio against $\xi$) exceeds $0.05$, the conventional level; the margin is computed in chapter 10'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: fig9-clusters
  where: Section 4; Fig. 9 caption
  statement: Clusters of particles with Omega > 2 Omega_avg (and > 5 and > 10 times for Specimens 2 and 6) show rotational mechanisms at alpha = 1.0
  statement_tex: 'Clusters of particles with $\Omega > 2\,\Omega_{\rm avg}$ (and $> 5$ and $> 10$ times for Specimens 2 and 6) show rotational mechanisms at $\alpha = 1.0$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s5-specimen3
  where: Section 5
  statement: Specimen 3 shows the largest effect of particle rotation of the six specimens and, near alpha ~ 0.9, the values closest to the glass-bead measurement
  statement_tex: 'Specimen 3 shows the largest effect of particle rotation of the six specimens and, near $\alpha \approx 0.9$, the values closest to the glass-bead measurement'
  kind: claim
  stated: true
  tolerance: 0
  status: not reproducible here
  reason: 'a comparison among the paper''s own six specimens; chapter 10 uses the one of our six with the smallest xi in Specimen 3''s place (Figs. 10 and 11 redone)'
  reason_tex: 'a comparison among the paper''s own six specimens; chapter 10 uses the one of our six with the smallest $\xi$ in Specimen 3''s place (Figs. 10 and 11 redone)'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s5-quartz-sand-agree
  where: Section 5; Fig. 10 caption
  statement: The quartz-sand range of nu at alpha ~ 0.8 compares well with the Specimen 3 DEM results
  statement_tex: 'The quartz-sand range of $\nu$ at $\alpha \approx 0.8$ compares well with the Specimen 3 DEM results'
  kind: claim
  stated: true
  tolerance: 0
  status: not reproducible here
  reason: 'a comparison with the paper''s Specimen 3, which is not available; chapter 10 draws our smallest-xi specimen against the quartz-sand range (Fig. 10 redone), for comparison only'
  reason_tex: 'a comparison with the paper''s Specimen 3, which is not available; chapter 10 draws our smallest-$\xi$ specimen against the quartz-sand range (Fig. 10 redone), for comparison only'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s5-cambou-no-match
  where: Section 5; Fig. 11 caption
  statement: For no value of mu can Eq. (19) match the Specimen 3 DEM curve as closely as Eq. (15) with xi = 0.55
  statement_tex: 'For no value of $\mu$ can Eq. (19) match the Specimen 3 DEM curve as closely as Eq. (15) with $\xi = 0.55$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s3-prior-models-miss
  where: Abstract; Section 1; Section 3 (end); Section 6
  statement: None of the prior theoretical models incorporating particle rotation comes close to the DEM results, whereas the present models can
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s6-chang-not-upper-bound
  where: Section 6
  statement: With particle rotation allowed, the Chang et al. (1995) static-hypothesis result does not provide an upper bound on Poisson's ratio
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: ''
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s5-xi-beta-corr
  where: Section 5; Fig. 12 caption
  statement: For the six specimens there is a strong correlation between xi and the average number of contacts per unit volume beta
  statement_tex: 'For the six specimens there is a strong correlation between $\xi$ and the average number of contacts per unit volume $\beta$'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): ''strong'' is R^2 >= 0.8 of the Eq. (20) line over every box specimen (|r| >= 0.89, the usual reading; the paper''s own R^2 is 0.905); the margin is computed in chapter 10'
  reason_tex: 'criterion (ours): ''strong'' is $R^2 \ge 0.8$ of the Eq. (20) line over every box specimen ($\lvert r\rvert \ge 0.89$, the usual reading; the paper''s own $R^2$ is $0.905$); the margin is computed in chapter 10'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: s5-size-indep
  where: Section 5
  statement: The xi-beta correlation appears independent of the number of spheres (3430 or 29 660), so the rotation effects are not boundary or size effects
  statement_tex: 'The $\xi$-$\beta$ correlation appears independent of the number of spheres (3430 or 29 660), so the rotation effects are not boundary or size effects'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'reproduced at the resolution of a straight line through the points, as in the paper''s Fig. 12 (the large specimens lie within 3 rms residuals of the small ones'' line); at equal radius growth the 29 660-sphere specimens'' xi is a little higher than the 3430-sphere ones'', by up to a few times the seed-to-seed scatter: a small size effect, shown in chapter 10; criterion (ours): the largest deviation of the large specimens from the small specimens'' line is at most 3 rms residuals of that line (three standard deviations: indistinguishable from its scatter); the margin is computed in chapter 10'
  reason_tex: 'reproduced at the resolution of a straight line through the points, as in the paper''s Fig. 12 (the large specimens lie within 3 rms residuals of the small ones'' line); at equal radius growth the 29 660-sphere specimens'' $\xi$ is a little higher than the 3430-sphere ones'', by up to a few times the seed-to-seed scatter: a small size effect, shown in chapter 10; criterion (ours): the largest deviation of the large specimens from the small specimens'' line is at most 3 rms residuals of that line (three standard deviations: indistinguishable from its scatter); the margin is computed in chapter 10'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: eq20-fit
  where: Section 5, Eq. (20); Fig. 12 caption
  statement: 'Best-fit line through the six (beta D^3, xi) points: xi = 0.164 beta D^3 - 0.143'
  statement_tex: 'Best-fit line through the six $(\beta D^3, \xi)$ points: $\xi = 0.164\,\beta D^3 - 0.143$'
  kind: claim
  stated: xi = 0.164*beta*D**3 - 0.143
  tolerance: 0
  status: differs
  reason: 'the line through (beta D^3, xi) of every one of our box specimens (both sizes, radius growths 0 to 0.12; xi fitted with Eq. 15) is flatter than Eq. (20) and our xi bends over towards 1 at large beta D^3: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  reason_tex: 'the line through $(\beta D^3, \xi)$ of every one of our box specimens (both sizes, radius growths $0$ to $0.12$; $\xi$ fitted with Eq. (15)) is flatter than Eq. (20) and our $\xi$ bends over towards 1 at large $\beta D^3$: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: eq20-slope
  where: Section 5, Eq. (20)
  statement: 'Slope of the Eq. (20) fit: 0.164'
  kind: number
  stated: 0.164
  tolerance: 0.0005
  status: differs
  reason: 'the line through (beta D^3, xi) of every one of our box specimens (both sizes, radius growths 0 to 0.12; xi fitted with Eq. 15) is flatter than Eq. (20) and our xi bends over towards 1 at large beta D^3: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  reason_tex: 'the line through $(\beta D^3, \xi)$ of every one of our box specimens (both sizes, radius growths $0$ to $0.12$; $\xi$ fitted with Eq. (15)) is flatter than Eq. (20) and our $\xi$ bends over towards 1 at large $\beta D^3$: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: eq20-intercept
  where: Section 5, Eq. (20)
  statement: 'Intercept of the Eq. (20) fit: -0.143'
  kind: number
  stated: -0.143
  tolerance: 0.0005
  status: differs
  reason: 'the line through (beta D^3, xi) of every one of our box specimens (both sizes, radius growths 0 to 0.12; xi fitted with Eq. 15) is flatter than Eq. (20) and our xi bends over towards 1 at large beta D^3: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  reason_tex: 'the line through $(\beta D^3, \xi)$ of every one of our box specimens (both sizes, radius growths $0$ to $0.12$; $\xi$ fitted with Eq. (15)) is flatter than Eq. (20) and our $\xi$ bends over towards 1 at large $\beta D^3$: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: eq20-r2
  where: Section 5, Eq. (20)
  statement: 'Coefficient of determination of the Eq. (20) fit: R^2 = 0.905'
  statement_tex: 'Coefficient of determination of the Eq. (20) fit: $R^2 = 0.905$'
  kind: number
  stated: 0.905
  tolerance: 0.0005
  status: differs
  reason: 'the line through (beta D^3, xi) of every one of our box specimens (both sizes, radius growths 0 to 0.12; xi fitted with Eq. 15) is flatter than Eq. (20) and our xi bends over towards 1 at large beta D^3: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  reason_tex: 'the line through $(\beta D^3, \xi)$ of every one of our box specimens (both sizes, radius growths $0$ to $0.12$; $\xi$ fitted with Eq. (15)) is flatter than Eq. (20) and our $\xi$ bends over towards 1 at large $\beta D^3$: Eq. (20) describes the paper''s six specimens, not ours (chapter 10, Fig. 12 redone)'
  notebook: notebooks/10-section4-random-specimens.ipynb

- id: lit-ar-voigt-shear-fails
  where: 'Agnolin & Roux (2007), Phys. Rev. E 76, 061304 (Part III), abstract; not the paper: compared in chapter 13'
  statement: 'Effective-medium (Voigt) estimates "badly fail for shear modulus G, especially in low z configurations"'
  statement_tex: 'Effective-medium (Voigt) estimates "badly fail for shear modulus $G$, especially in low $z$ configurations"'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): in every rotation-free state of the coordination cache, at every alpha (0 to 2), G/G_Voigt lies below kappa/kappa_affine, and the seed mean of G/G_Voigt rises with z at every alpha; G/G_Voigt falls to 0.07 near jamming at alpha = 0. Qualitative: the abstract gives no number'
  reason_tex: 'criterion (ours): in every rotation-free state of the coordination cache, at every $\alpha$ ($0$ to $2$), $G/G_{\rm Voigt}$ lies below $\kappa/\kappa_{\rm affine}$, and the seed mean of $G/G_{\rm Voigt}$ rises with $z$ at every $\alpha$; $G/G_{\rm Voigt}$ falls to $0.07$ near jamming at $\alpha = 0$. Qualitative: the abstract gives no number'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-ar-voigt-bulk-good
  where: 'Agnolin & Roux (2007), Phys. Rev. E 76, 061304 (Part III), abstract; not the paper: compared in chapter 13'
  statement: 'Effective-medium (Voigt) approaches "provide good estimates of bulk modulus B"'
  statement_tex: 'Effective-medium (Voigt) approaches "provide good estimates of bulk modulus $B$"'
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'criterion (ours): the affine kappa within 10 % of the packing''s (kappa/kappa_affine >= 0.9) in every rotation-free state at every alpha > 0 (their packings carry tangential forces). Ours falls to 0.79 at alpha = 0.1 and 0.86 at alpha = 0.5 in the least compressed states (0.64 frictionless), reaching 0.9 only well above jamming: with linear springs and no pressure the bulk modulus is not affine near jamming. The contrast with G (lit-ar-voigt-shear-fails) is reproduced; their Hertz-Mindlin contacts under pressure are not our linear springs'
  reason_tex: 'criterion (ours): the affine $\kappa$ within 10 % of the packing''s ($\kappa/\kappa_{\rm affine} \ge 0.9$) in every rotation-free state at every $\alpha > 0$ (their packings carry tangential forces). Ours falls to $0.79$ at $\alpha = 0.1$ and $0.86$ at $\alpha = 0.5$ in the least compressed states ($0.64$ frictionless), reaching $0.9$ only well above jamming: with linear springs and no pressure the bulk modulus is not affine near jamming. The contrast with $G$ (lit-ar-voigt-shear-fails) is reproduced; their Hertz-Mindlin contacts under pressure are not our linear springs'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-ar-bulk-bracketed
  where: 'Agnolin & Roux (2007), Phys. Rev. E 76, 061304 (Part III), abstract; not the paper: compared in chapter 13'
  statement: 'The bulk modulus "can be accurately bracketed" (by the Voigt and Reuss bounds)'
  kind: claim
  stated: true
  tolerance: 0
  status: not comparable
  reason: 'their Reuss construction (a lower bound) cannot be read here, only the abstract; the paper''s uniform-stress estimate nearest to it (Eq. 13 at xi = 1) is not a bound for our packings (chapter 13 shows our G above and below it)'
  reason_tex: 'their Reuss construction (a lower bound) cannot be read here, only the abstract; the paper''s uniform-stress estimate nearest to it (Eq. (13) at $\xi = 1$) is not a bound for our packings (chapter 13 shows our $G$ above and below it)'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-ar-shear-indeterminacy
  where: 'Agnolin & Roux (2007), Phys. Rev. E 76, 061304 (Part III), abstract; not the paper: compared in chapter 13'
  statement: 'In poorly coordinated packings the shear modulus "tends to vary proportionally to the degree of force indeterminacy"'
  kind: claim
  stated: true
  tolerance: 0
  status: not comparable
  reason: 'the poorly coordinated regime is not sampled: our least coordinated frictional networks have z = 5.83, 1.83 above z_iso = 4 (rotation free), and G per unit force indeterminacy falls steadily over our range (chapter 13, exercise); the stored abstract is cut off mid-sentence'
  reason_tex: 'the poorly coordinated regime is not sampled: our least coordinated frictional networks have $z = 5.83$, $1.83$ above $z_{\rm iso} = 4$ (rotation free), and $G$ per unit force indeterminacy falls steadily over our range (chapter 13, exercise); the stored abstract is cut off mid-sentence'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-makse-affine-bulk
  where: 'Makse, Gland, Johnson & Schwartz, Phys. Rev. Lett. 83, 5070 (1999) and Phys. Rev. E 70, 061302 (2004), abstracts; not the paper: compared in chapter 13'
  statement: 'The affine assumption "is found to be valid for K(p)"'
  statement_tex: 'The affine assumption "is found to be valid for $K(p)$"'
  kind: claim
  stated: true
  tolerance: 0
  status: differs
  reason: 'criterion (ours), as for lit-ar-voigt-bulk-good: kappa/kappa_affine >= 0.9 in every rotation-free state at every alpha > 0; ours falls to 0.79 (alpha = 0.1) near jamming. Their K(p) is of Hertz-Mindlin packings under pressure, ours of linear springs, so the difference is one of degree'
  reason_tex: 'criterion (ours), as for lit-ar-voigt-bulk-good: $\kappa/\kappa_{\rm affine} \ge 0.9$ in every rotation-free state at every $\alpha > 0$; ours falls to $0.79$ ($\alpha = 0.1$) near jamming. Their $K(p)$ is of Hertz-Mindlin packings under pressure, ours of linear springs, so the difference is one of degree'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-makse-affine-shear
  where: 'Makse, Gland, Johnson & Schwartz, Phys. Rev. Lett. 83, 5070 (1999) and Phys. Rev. E 70, 061302 (2004), abstracts; not the paper: compared in chapter 13'
  statement: 'The affine assumption "breaks down seriously for mu(p)", "particularly for packings without tangential forces"'
  statement_tex: 'The affine assumption "breaks down seriously for $\mu(p)$", "particularly for packings without tangential forces"'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): in every rotation-free state and alpha, G/G_Voigt lies below kappa/kappa_affine, and at every growth the frictionless (alpha = 0) seed mean of G/G_Voigt is the lowest of all alphas. Qualitative: the abstracts give no number'
  reason_tex: 'criterion (ours): in every rotation-free state and $\alpha$, $G/G_{\rm Voigt}$ lies below $\kappa/\kappa_{\rm affine}$, and at every growth the frictionless ($\alpha = 0$) seed mean of $G/G_{\rm Voigt}$ is the lowest of all values of $\alpha$. Qualitative: the abstracts give no number'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-makse-pressure-scaling
  where: 'Makse, Gland, Johnson & Schwartz, Phys. Rev. Lett. 83, 5070 (1999) and Phys. Rev. E 70, 061302 (2004), abstracts; not the paper: compared in chapter 13'
  statement: 'The moduli''s scaling with pressure p of Hertz-Mindlin packings (K and mu against p, and mu/K as p goes to 0)'
  statement_tex: 'The moduli''s scaling with pressure $p$ of Hertz-Mindlin packings ($K$ and $\mu$ against $p$, and $\mu/K$ as $p \to 0$)'
  kind: claim
  stated: true
  tolerance: 0
  status: not comparable
  reason: 'linear contact springs carry no pressure: our moduli depend on the contact network (z) only, not on p, and the scaling exponents stated in the papers'' results cannot be read here (abstracts only)'
  reason_tex: 'linear contact springs carry no pressure: our moduli depend on the contact network ($z$) only, not on $p$, and the scaling exponents stated in the papers'' results cannot be read here (abstracts only)'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: lit-zaccone-linear-2d
  where: 'Zaccone & Scossa-Romano (2011), Phys. Rev. B 83, 184205, abstract; not the paper: compared in chapter 13'
  statement: 'With central forces the shear modulus vanishes "at the isostatic point with the linear law mu ~ (z - 2d)"'
  statement_tex: 'With central forces the shear modulus vanishes "at the isostatic point with the linear law $\mu \sim (z - 2d)$"'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'criterion (ours): at alpha = 0 the least-squares line through G of the near-isostatic states (growths 0.002, 0.005, 0.01, every seed) vanishes within 3 standard errors of z = 2d = 6; it vanishes at z0 = 6.002 +- 0.007. The prefactor cannot be read here'
  reason_tex: 'criterion (ours): at $\alpha = 0$ the least-squares line through $G$ of the near-isostatic states (growths $0.002$, $0.005$, $0.01$, every seed) vanishes within 3 standard errors of $z = 2d = 6$; it vanishes at $z_0 = 6.002 \pm 0.007$. The prefactor cannot be read here'
  notebook: notebooks/13-xi-against-coordination.ipynb

- id: tool-hertz-kappa
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against LAMMPS''s strain probe of its own 3000-sphere Hertz-Mindlin packing (derivations/data/cache/hertz_mindlin.json); compared in chapter 12'
  statement: 'With --law hertz-mindlin (each contact''s own stiffness from its overlap), the command''s bulk modulus of the packing is LAMMPS''s strain probe''s: relative deviation 0 within 1.5 %'
  statement_tex: 'With `--law hertz-mindlin` (each contact''s own stiffness from its overlap), the command''s bulk modulus of the packing is LAMMPS''s strain probe''s: relative deviation 0 within 1.5 %'
  kind: number
  stated: 0
  tolerance: 0.015
  status: reproduced
  reason: 'criterion (issue 22): within 1.5 % of the probe''s K. The value is kappa_command / K_LAMMPS - 1'
  reason_tex: 'criterion (issue 22): within 1.5 % of the probe''s $K$. The value is $\kappa_{\rm command}/K_{\rm LAMMPS} - 1$'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-hertz-shear
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against LAMMPS''s strain probe of its own 3000-sphere Hertz-Mindlin packing (derivations/data/cache/hertz_mindlin.json); compared in chapter 12'
  statement: 'With --law hertz-mindlin, the command''s shear modulus (isotropic projection) is LAMMPS''s strain probe''s (the same projection of its six columns): relative deviation 0 within 1.5 %'
  statement_tex: 'With `--law hertz-mindlin`, the command''s shear modulus (isotropic projection) is LAMMPS''s strain probe''s (the same projection of its six columns): relative deviation 0 within 1.5 %'
  kind: number
  stated: 0
  tolerance: 0.015
  status: reproduced
  reason: 'criterion (issue 22): within 1.5 % of the probe''s G. The value is G_command / G_LAMMPS - 1'
  reason_tex: 'criterion (issue 22): within 1.5 % of the probe''s $G$. The value is $G_{\rm command}/G_{\rm LAMMPS} - 1$'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-hertz-pressure
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against LAMMPS''s strain probe of its own 3000-sphere Hertz-Mindlin packing (derivations/data/cache/hertz_mindlin.json); compared in chapter 12'
  statement: 'The pressure of the contact forces that the Hertz-Mindlin law gives at the data file''s geometry is LAMMPS''s virial pressure: relative deviation 0 within 2 %'
  kind: number
  stated: 0
  tolerance: 0.02
  status: reproduced
  reason: 'criterion (issue 22): within 2 % of LAMMPS''s virial. The value is p_command / p_LAMMPS - 1'
  reason_tex: 'criterion (issue 22): within 2 % of LAMMPS''s virial. The value is $p_{\rm command}/p_{\rm LAMMPS} - 1$'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-hertz-uniform-kappa
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against LAMMPS''s strain probe of its own 3000-sphere Hertz-Mindlin packing (derivations/data/cache/hertz_mindlin.json); compared in chapter 12'
  statement: 'With one uniform K_n and K_t for every contact (the mean Hertz-Mindlin stiffness of the packing''s contacts, the command before issue 22) the bulk modulus would also be LAMMPS''s within 1.5 %'
  statement_tex: 'With one uniform $K_n$ and $K_t$ for every contact (the mean Hertz-Mindlin stiffness of the packing''s contacts, the command before issue 22) the bulk modulus would also be LAMMPS''s within 1.5 %'
  kind: number
  stated: 0
  tolerance: 0.015
  status: differs
  reason: 'it is about 7 % low, of which the affine sum accounts for 1 %: the Hertz-Mindlin stiffness follows the load (k_n grows as the cube root of the normal force; the stiffest fifth of the contacts carry over 40 % of the pressure), and one mean stiffness softens those force chains and stiffens the contacts that carry little. Shows why the command takes the contact law, not one K_n'
  reason_tex: 'it is about 7 % low, of which the affine sum accounts for 1 %: the Hertz-Mindlin stiffness follows the load ($k_n$ grows as the cube root of the normal force; the stiffest fifth of the contacts carry over 40 % of the pressure), and one mean stiffness softens those force chains and stiffens the contacts that carry little. Shows why the command takes the contact law, not one $K_n$'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-jaxmd-prestress
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against jax-md''s athermal_moduli of ten jammed soft-sphere packings (derivations/data/reference/jaxmd); compared in chapter 12'
  statement: 'With --prestress (the geometric stiffness of the contact forces), the command''s 6 x 6 stiffness of each packing is jax-md''s athermal_moduli, (1/V) d2U/de2: the largest relative Frobenius deviation over the ten packings is 0 within 1e-5'
  statement_tex: 'With `--prestress` (the geometric stiffness of the contact forces), the command''s $6\times6$ stiffness of each packing is jax-md''s `athermal_moduli`, $\frac{1}{V}\,\partial^2 U/\partial\varepsilon^2$: the largest relative Frobenius deviation over the ten packings is $0$ within $10^{-5}$'
  kind: number
  stated: 0
  tolerance: 0.00001
  status: reproduced
  reason: 'criterion (issue 22): 1e-5, the relative Frobenius norm of the difference of the Voigt matrices; jax-md''s own conjugate-gradient tolerance limits the agreement'
  reason_tex: 'criterion (issue 22): $10^{-5}$, the relative Frobenius norm of the difference of the Voigt matrices; jax-md''s own conjugate-gradient tolerance limits the agreement'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-jaxmd-springs
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against jax-md''s athermal_moduli of ten jammed soft-sphere packings (derivations/data/reference/jaxmd); compared in chapter 12'
  statement: 'Without --prestress, the command''s 6 x 6 stiffness is that of the spring network (each contact a linear spring of stiffness U''''(r), as jax-md''s files give it): the largest relative Frobenius deviation over the ten packings is 0 within 1e-8'
  statement_tex: 'Without `--prestress`, the command''s $6\times6$ stiffness is that of the spring network (each contact a linear spring of stiffness $U''''(r)$, as jax-md''s files give it): the largest relative Frobenius deviation over the ten packings is $0$ within $10^{-8}$'
  kind: number
  stated: 0
  tolerance: 0.00000001
  status: reproduced
  reason: 'criterion (issue 22): 1e-8'
  reason_tex: 'criterion (issue 22): $10^{-8}$'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-jaxmd-without-prestress
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against jax-md''s athermal_moduli of ten jammed soft-sphere packings (derivations/data/reference/jaxmd); compared in chapter 12'
  statement: 'Leaving out the pre-stress would not matter near jamming: without --prestress the 6 x 6 would still be jax-md''s athermal_moduli within 1e-5 for at least one of the ten packings (the smallest relative Frobenius deviation)'
  statement_tex: 'Leaving out the pre-stress would not matter near jamming: without `--prestress` the $6\times6$ would still be jax-md''s `athermal_moduli` within $10^{-5}$ for at least one of the ten packings (the smallest relative Frobenius deviation)'
  kind: number
  stated: 0
  tolerance: 0.00001
  status: differs
  reason: 'the smallest deviation is about 5 %, the largest 18 %; the shear modulus without the pre-stress is 1.5 to 25 times jax-md''s. The pre-stress acts through the soft modes of the non-affine relaxation and does not become small near jamming'
  notebook: notebooks/12-your-packings-moduli.ipynb

- id: tool-jaxmd-unstable
  where: 'Not the paper: the book''s own claim about granular-moduli (issue 22), against jax-md''s athermal_moduli of ten jammed soft-sphere packings (derivations/data/reference/jaxmd); compared in chapter 12'
  statement: 'The packings whose fixed box is unstable (the 6 x 6 with the pre-stress has a negative eigenvalue) are the packings jax-md finds unstable'
  statement_tex: 'The packings whose fixed box is unstable (the $6\times6$ with the pre-stress has a negative eigenvalue) are the packings jax-md finds unstable'
  kind: claim
  stated: true
  tolerance: 0
  status: reproduced
  reason: 'six of the ten in both; a network without the pre-stress is never unstable'
  notebook: notebooks/12-your-packings-moduli.ipynb

# end of the ledger: 197 entries
