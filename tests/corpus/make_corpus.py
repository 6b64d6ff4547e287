#!/usr/bin/env python3
# Writes the bad-input corpus beside it (tests/corpus/<reader>/): every file a bad input with the
# message it must give in its first line (# expect: REGEX). Run it again when the formats change;
# the files are the test (tests/cli/test_corpus.cpp), this only says how they were made.
import os, subprocess
root = os.path.dirname(os.path.abspath(__file__))
paper = subprocess.run(['git', '-C', root, 'show', 'HEAD:scenarios/paper.yaml'], capture_output=True, text=True).stdout
sample = open(os.path.join(root, '..', '..', 'scenarios', 'servo-step.csv')).read()

def write(folder, name, body, expect, exit_code=2, binary=False):
    os.makedirs(f'{root}/{folder}', exist_ok=True)
    head = f'# expect: {expect}\n' + (f'# exit: {exit_code}\n' if exit_code != 2 else '')
    data = head.encode() + (body if binary else body.encode())
    open(f'{root}/{folder}/{name}', 'wb').write(data)

def variant(edits):
    t = paper
    for a, b in edits:
        assert a in t, a
        t = t.replace(a, b, 1)
    return t

S = [  # scenario: (name, edits, regex after "file:")
 ('missing_key', [('    epsilon: 0.1\n    disturbance_bound: 2000\n  boundary', '    disturbance_bound: 2000\n  boundary')], r'[0-9]+: controllers\.classic\.epsilon: missing key'),
 ('mistyped_key', [('  k_pre: 88', '  k_pree: 88')], r'[0-9]+: motor\.k_pre: missing key \(is .k_pree. a typo\?\)'),
 ('unknown_key', [('  u_max_v: 10 ', '  u_max_v: 10\n  u_min_v: 0 ')], r'[0-9]+: simulation\.u_min_v: unknown key'),
 ('not_a_number', [('k_pre: 88', 'k_pre: eighty-eight')], r'[0-9]+: motor\.k_pre: expected a finite number > 0'),
 ('nan', [('k_pre: 88', 'k_pre: .nan')], r'[0-9]+: motor\.k_pre: expected a finite number > 0'),
 ('infinite_inertia', [('j_motor: 0.39', 'j_motor: .inf')], r'[0-9]+: motor\.j_motor: expected a finite number > 0'),
 ('negative_resistance', [('r_p: 5.09', 'r_p: -5.09')], r'[0-9]+: motor\.r_p: expected a finite number > 0'),
 ('huge_motor_value', [('k_pre: 88', 'k_pre: 1e308')], r'[0-9]+: motor: its values give no finite plant'),
 ('zero_sample_time', [('sample_time_s: 0.001', 'sample_time_s: 0')], r'[0-9]+: simulation\.sample_time_s: expected a finite number > 0'),
 ('too_many_samples', [('sample_time_s: 0.001', 'sample_time_s: 1.15e-7')], r' simulation: 1e\+08 samples'),
 ('negative_link', [('distal_mm: 244, elbow: 1}', 'distal_mm: -244, elbow: 1}')], r'[0-9]+: geometry\.legs\[0\]\.distal_mm: expected a finite number > 0'),
 ('bad_elbow', [('elbow: 1}', 'elbow: 2}')], r'[0-9]+: geometry\.legs\[0\]\.elbow: expected 1 or -1, got 2'),
 ('two_legs', [], None),
 ('unreachable', [('end_mm: [300, 300]', 'end_mm: [600, 300]')], r' motion: leg 1 .*beyond its reach'),
 ('bad_time_scaling', [('time_scaling: minimum_jerk', 'time_scaling: cubic')], r'[0-9]+: motion\.time_scaling: expected minimum_jerk or minimum_snap'),
 ('bad_truth_kind', [('  kind: mechanism', '  kind: rigid')], r'[0-9]+: truth\.kind: expected reduced, motor or mechanism'),
 ('bad_disturbance_type', [('{type: step,', '{type: ramp,')], r'[0-9]+: disturbance\[1\]\.type: expected constant, step, sinusoid or band_limited_random'),
 ('negative_seed', [('seed: 2024', 'seed: -1')], r'[0-9]+: disturbance\[2\]\.seed: expected a whole number >= 0'),
 ('fractional_components', [('components: 32', 'components: 3.5')], r'[0-9]+: disturbance\[2\]\.components: expected a whole number'),
 ('c0_zero', [('surface: {c0: 10000, c1: 200}', 'surface: {c0: 0, c1: 200}')], r'[0-9]+: controllers\.classic\.surface\.c0: expected a finite number > 0, got 0'),
 ('negative_gain', [('    kp: 1500', '    kp: -1500')], r'[0-9]+: controllers\.pid\.kp: expected a finite number >= 0'),
 ('point_of_three', [('start_mm: [250, 250]', 'start_mm: [250, 250, 0]')], r'[0-9]+: motion\.start_mm: expected a list of 2 numbers'),
 ('section_is_text', [('simulation:\n', 'simulation: fast\nunused:\n')], r'[0-9]+: simulation: expected a mapping'),
 ('repeated_key', [('name: paper\n', 'name: paper\nname: again\n')], r'[0-9]+: name: the key appears twice \(first at line [0-9]+\)'),
 ('repeated_section', [('simulation:\n', 'simulation: {sample_time_s: 0.001, u_max_v: 10, divergence_limit_rad: 10}\nsimulation:\n')], r'[0-9]+: simulation: the key appears twice'),
 ('repeated_controller', [('controllers:\n', 'controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n')], r'[0-9]+: controllers\.pid: the key appears twice'),
 ('second_document', [('name: paper\n', 'name: paper\n---\nname: other\n')], r'[0-9]+: a second YAML document'),
 # Issue 20: checks across keys, and the library's own, named no file or line.
 ('move_shorter_than_a_sample', [('  duration_s: 10', '  duration_s: 1e-300')], r'[0-9]+: motion\.duration_s: 1e-300 s is shorter than one sample'),
 ('spread_too_large', [('spread_alpha: 1', 'spread_alpha: 1000')], r'[0-9]+: controllers\.fuzzy\.spread_alpha: 1000 makes neighbouring term centres coincide'),
 ('malformed', [('motion:\n', 'motion: [\n')], r'[0-9]+: malformed YAML'),
 ('tab_indent', [('  k_pre: 88', '\tk_pre: 88')], r'[0-9]+: malformed YAML'),
 ('list_at_top', None, r' expected a YAML mapping at the top level'),
 ('empty', None, r' expected a YAML mapping at the top level'),
 ('non_scalar_key', [('name: paper\n', 'name: paper\n? [a, b]\n: 1\n')], r'[0-9]+: \?: expected a plain key, got a list'),
 ('alias_bomb', None, r'[0-9]+: (a: unknown key|malformed YAML)'),
 ('deep_nesting', None, r'[0-9]+: (malformed YAML|deep: unknown key)'),
]
for name, edits, expect in S:
    if name == 'two_legs':
        t = paper
        a = t.index('    - {base_mm: [433, 500]')
        b = t.index('\n', a) + 1
        t = t[:a] + t[b:]
        write('scenario', name + '.yaml', t, r'[0-9]+: geometry\.legs: expected 3 legs, got 2'); continue
    if name == 'list_at_top': write('scenario', name + '.yaml', '- 1\n- 2\n', expect); continue
    if name == 'empty': write('scenario', name + '.yaml', '', expect); continue
    if name == 'alias_bomb':
        lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
        for i, c in enumerate('bcdefghi'):
            prev = 'abcdefghi'[i]
            lines.append(f'{c}: &{c} [*{prev},*{prev},*{prev},*{prev},*{prev},*{prev},*{prev},*{prev},*{prev}]')
        write('scenario', name + '.yaml', '\n'.join(lines) + '\n', r'[0-9]+: name: missing key'); continue
    if name == 'deep_nesting':
        write('scenario', name + '.yaml', 'deep: ' + '[' * 2000 + ']' * 2000 + '\n', r'[0-9]*:? ?(malformed YAML|name: missing key)'); continue
    write('scenario', name + '.yaml', variant(edits), expect)
write('scenario', 'invalid_utf8_name.yaml', variant([('name: paper', 'name: "pa\udcffper"')]).encode('utf-8', 'surrogateescape'),
      r'[0-9]+: expected UTF-8 text, got the byte 0xFF', binary=True)
# Found by scripts/fuzz.sh (yaml, 60 s): a text starting with ',' made yaml-cpp's LoadAll build
# documents without end (bad_alloc at 4 GB, 90 s).
write('scenario', 'fuzz_leading_comma.yaml', ', #`simulation.initial_error`\n' + paper, r'[0-9]+: a second YAML document')
write('scenario', 'overlong_utf8_name.yaml', variant([('name: paper', 'name: "\udcc0\udcafetc"')]).encode('utf-8', 'surrogateescape'),
      r'[0-9]+: expected UTF-8 text', binary=True)
# Issue 20: a latin-1 byte in a comment, and a directive after the document's end, were accepted.
write('scenario', 'latin1_comment.yaml', variant([('# Friction is on the motor side', '# Friction (caf\udce9) is on the motor side')]).encode('utf-8', 'surrogateescape'),
      r'[0-9]+: expected UTF-8 text, got the byte 0xE9', binary=True)
write('scenario', 'directive_after_end.yaml', paper + '...\n%YAML 1.2\n', r'[0-9]+: text after the document.s end \(.\.\.\.. at line [0-9]+\)')

G = [  # gains files, given to simulate --controller fuzzy
 ('empty_controllers', 'controllers: {}\n', r'[0-9]+: controllers: holds no gains for the fuzzy controller'),
 ('other_controller', 'controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n', r'[0-9]+: controllers: holds no gains for the fuzzy controller'),
 ('no_controllers', 'gains: {}\n', r'[0-9]+: controllers: missing key'),
 ('incomplete', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5}\n', r'[0-9]+: controllers\.fuzzy\.spread_alpha: missing key'),
 ('unknown_controller', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n  lqr: {q: 1}\n', r'[0-9]+: controllers\.lqr: unknown key'),
 ('negative_scale', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: -2, output_scale: 0.5, spread_alpha: 1}\n', r'[0-9]+: controllers\.fuzzy\.input_scale: expected a finite number > 0'),
 ('repeated_controller', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n  fuzzy: {surface: {c0: 9, c1: 6}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n', r'[0-9]+: controllers\.fuzzy: the key appears twice'),
 ('repeated_gain', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, k: 0.2, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n', r'[0-9]+: controllers\.fuzzy\.k: the key appears twice'),
 ('second_document', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n---\ncontrollers: {}\n', r'[0-9]+: a second YAML document'),
 ('extra_top_key', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\nnotes: tuned by hand\n', r'[0-9]+: notes: unknown key'),
 ('surface_mistyped', 'controllers:\n  fuzzy: {surfce: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1}\n', r'[0-9]+: controllers\.fuzzy\.surface: missing key \(is .surfce. a typo\?\)'),
 ('malformed', 'controllers:\n  fuzzy: {surface: {c0: 900\n', r'[0-9]+: malformed YAML'),
 ('spread_too_large', 'controllers:\n  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1000}\n', r'[0-9]+: controllers\.fuzzy\.spread_alpha: 1000 makes neighbouring term centres coincide'),
]
for name, text, expect in G: write('gains', name + '.yaml', text, expect)

P = [  # plant files, given to simulate --plant
 ('b0_zero', 'plant: {a0: 0, a1: 121076, a2: 476.7, b0: 0}\n', r'[0-9]+: plant\.b0: must not be 0'),
 ('a1_nan', 'plant: {a0: 0, a1: .nan, a2: 476.7, b0: 3007}\n', r'[0-9]+: plant\.a1: expected a finite number'),
 ('b0_text', 'plant: {a0: 0, a1: 121076, a2: 476.7, b0: big}\n', r'[0-9]+: plant\.b0: expected a finite number'),
 ('missing_a2', 'plant: {a0: 0, a1: 121076, b0: 3007}\n', r'[0-9]+: plant\.a2: missing key'),
 ('mistyped_plant', 'plnt: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}\nfit: {fit_percent: 99}\n', r'[0-9]+: plant: missing key \(is .plnt. a typo\?\)'),
 ('unknown_coefficient', 'plant: {a0: 0, a1: 121076, a2: 476.7, a3: 1, b0: 3007}\n', r'[0-9]+: plant\.a3: unknown key'),
 ('repeated_coefficient', 'plant: {a0: 0, a1: 121076, a1: 5, a2: 476.7, b0: 3007}\n', r'[0-9]+: plant\.a1: the key appears twice'),
 ('plant_is_a_list', 'plant: [0, 121076, 476.7, 3007]\n', r'[0-9]+: plant: expected a mapping'),
 ('second_document', 'plant: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}\n---\nplant: {}\n', r'[0-9]+: a second YAML document'),
 # Issue 20: a plant whose fit left a coefficient undetermined was simulated and tuned.
 ('undetermined_coefficient', 'plant: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}\nstandard_errors: {a0: 0, a1: .inf, a2: 3, b0: 4}\n', r'[0-9]+: standard_errors\.a1: the fit did not determine this coefficient'),
]
for name, text, expect in P: write('plant', name + '.yaml', text, expect)

motor = paper[paper.index('motor:'):paper.index('\n\n', paper.index('motor:'))] + '\n'
M = [  # motor files, given to identify --motor
 ('missing_k_i', motor.replace('  k_i: 2.2', '  # k_i removed'), r'[0-9]+: motor\.k_i: missing key'),
 ('zero_gear', motor.replace('gear_ratio: 40', 'gear_ratio: 0'), r'[0-9]+: motor\.gear_ratio: expected a finite number > 0'),
 ('unknown_key', motor.replace('  k_pre: 88', '  k_pre: 88\n  k_x: 1'), r'[0-9]+: motor\.k_x: unknown key'),
 ('negative_friction', motor + 'motor_extras: {viscous_friction: -1}\n', r'[0-9]+: motor_extras\.viscous_friction: expected a finite number >= 0'),
 ('repeated_key', motor.replace('  k_pre: 88', '  k_pre: 88\n  k_pre: 89'), r'[0-9]+: motor\.k_pre: the key appears twice'),
 ('no_motor', 'motr:\n  k_pre: 88\n', r'[0-9]+: motor: missing key \(is .motr. a typo\?\)'),
]
for name, text, expect in M: write('motor', name + '.yaml', text, expect)

header_at = sample.index('t_s,u_v,y_rad')
comment, rows = sample[:header_at], sample[header_at:].split('\n')
def csv_with(row_edits=None, header=None, cut=None):
    r = list(rows)
    if header is not None: r[0] = header
    for k, v in (row_edits or {}).items(): r[k] = v
    if cut is not None: r = r[:cut]
    return '\n'.join(r)
def line_of(k): return 3 + k  # line 1: the expectation, 2: the header, 3: data row 0
C = [
 ('non_numeric', csv_with({101: '0.1,1,twelve'}), rf'{line_of(100)}: column .y. \(field 3\): expected a number, got .twelve.'),
 ('nan', csv_with({8: '0.007,nan,0'}), rf'{line_of(7)}: column .u. \(field 2\): expected a finite number'),
 ('inf', csv_with({9: '0.008,0,inf'}), rf'{line_of(8)}: column .y. \(field 3\): expected a finite number'),
 ('time_not_increasing', csv_with({501: '0.499,1,0.012'}), rf'{line_of(500)}: column .t. \(field 1\): time must increase strictly'),
 ('too_few_samples', csv_with(cut=41), r'[0-9]+: only 40 samples, at least 50'),
 ('missing_column', csv_with(header='t_s,u_v,theta'), rf'{line_of(-1)}: header: missing column .y. \(or .y_rad.\)'),
 ('duplicate_column', csv_with(header='t_s,u_v,y_rad,y'), rf'{line_of(-1)}: header: column .y. appears twice'),
 ('short_row', csv_with({12: '0.011,1'}), rf'{line_of(11)}: expected 3 fields as in the header'),
 ('empty_field', csv_with({5: '0.004,,0'}), rf'{line_of(4)}: column .u. \(field 2\): expected a number, got ..'),
 ('trailing_garbage', csv_with({6: '0.005,1,2x'}), rf'{line_of(5)}: column .y. \(field 3\): expected a number, got .2x.'),
 ('unclosed_quote', csv_with({7: '"0.006,1,0'}), rf'{line_of(6)}: column .t. \(field 1\): expected a number, got ."0\.006.'),
 ('mixed_delimiters', csv_with(header='t_s;u_v;y_rad'), rf'{line_of(0)}: expected 3 fields as in the header \(line 2\), got 1'),
 ('no_header', '# only comments\n\n', r'[0-9]+: no header'),
 ('hex_number', csv_with({10: '0.009,0x1,0'}), rf'{line_of(9)}: column .u. \(field 2\): expected a number'),
]
C += [
 # Issue 20: a cell of a megabyte was echoed whole in the message.
 ('long_cell', csv_with({30: '0.029,1,' + '9' * 100000}), rf'{line_of(29)}: column .y. \(field 3\): expected a number, got .9{{37}}\.\.\..'),
]
for name, text, expect in C: write('csv', name + '.csv', text, expect)
# Issue 20: records scaled past what a fit's statistics carry gave "fit 100 %" or infinite errors.
def scaled(column, factor):
    out = [rows[0]]
    for r in rows[1:]:
        if not r: continue
        v = [float(x) for x in r.split(',')]
        v[column] *= factor
        out.append(','.join(repr(x) for x in v))
    return '\n'.join(out) + '\n'
write('csv', 'y_times_1e-300.csv', scaled(2, 1e-300), r'[0-9]+: column .y. \(field 3\): the largest magnitude is [-+.e0-9]+, outside \[1e-30, 1e\+30\]')
write('csv', 'u_times_1e-300.csv', scaled(1, 1e-300), r'[0-9]+: column .u. \(field 2\): the largest magnitude is 1e-300')
write('csv', 't_times_1e300.csv', scaled(0, 1e300), r'[0-9]+: column .t. \(field 1\): the mean sample step is 1e\+297 s')
constant = '\n'.join([rows[0]] + [','.join(r.split(',')[:2] + ['0.5']) for r in rows[1:] if r])
write('csv', 'constant_output.csv', constant + '\n', r' column .y.: the output does not vary')
# flc: rule bases (`simulate --flc`) fuzzysmc cannot run, from the golden export (tests/cli/golden).
# The expectation line comes first, so a line number in the file is one more than in the golden.
fll = open(os.path.join(root, '..', 'cli', 'golden', 'fuzzy.fll')).read()
fis = open(os.path.join(root, '..', 'cli', 'golden', 'fuzzy.fis')).read()
def edited(text, a, b):
    assert a in text, a
    return text.replace(a, b, 1)
def line_in(text, a): return text[:text.index(a)].count('\n') + 2
F = [  # (file, base, from, to, regex after "file:")
 ('sugeno.fll', fll, 'Centroid 1000', 'WeightedAverage TakagiSugeno', 'defuzzifier: WeightedAverage \\(a Takagi-Sugeno system\\) is unsupported'),
 ('two_inputs.fll', fll, 'OutputVariable: U', 'InputVariable: T\nOutputVariable: U', 'a second InputVariable is unsupported'),
 ('gaussian.fll', fll, 'term: SZ Triangle -1.9438461981753088 0 1.9438461981753088', 'term: SZ Gaussian 0 1', "term .SZ. of type gaussian is unsupported"),
 ('product.fll', fll, 'implication: Minimum', 'implication: AlgebraicProduct', 'implication: AlgebraicProduct is unsupported'),
 ('sum.fll', fll, 'aggregation: Maximum', 'aggregation: AlgebraicSum', 'aggregation: AlgebraicSum is unsupported'),
 ('connective.fll', fll, 'rule: if S is SZ then', 'rule: if S is SZ or S is SPS then', "a rule connective \\(.or.\\) is unsupported"),
 ('hedge.fll', fll, 'rule: if S is SZ then', 'rule: if S is very SZ then', "the hedge .very. is unsupported"),
 ('unknown_term.fll', fll, 'then U is UZ', 'then U is UZERO', "rule: variable U has no term .UZERO."),
 ('not_a_number.fll', fll, 'range: -1.56 1.56', 'range: -1.56 big', "range: expected a number, got .big."),
 ('sugeno.fis', fis, "Type='mamdani'", "Type='sugeno'", "Type='sugeno' \\(Takagi-Sugeno\\) is unsupported"),
 ('two_inputs.fis', fis, 'NumInputs=1', 'NumInputs=2', 'NumInputs=2 is unsupported'),
 ('gaussmf.fis', fis, "'SZ':'trimf',[-1.9438461981753088 0 1.9438461981753088]", "'SZ':'gaussmf',[1 0]", "term .SZ. of type gaussmf is unsupported"),
 ('weight.fis', fis, '4, 4 (1) : 1', '4, 4 (0.5) : 1', 'a rule weight other than 1 is unsupported'),
]
for name, base, a, b, expect in F:
    stem, extension = name.split('.')
    write('flc', f'{extension}_{stem}.{extension}', edited(base, a, b), f'{line_in(base, a)}: {expect}')  # test names are stems
print(sum(len(files) for folder, _, files in os.walk(root) if folder != root), 'files')
