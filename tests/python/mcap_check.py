"""Reads an MCAP log of `agv` with the `mcap` reader and checks it against the run's trajectory.csv.

Usage: mcap_check.py RUN.mcap trajectory.csv [physics] [estimator] [ekf]

The words name the column groups the run has, so the topics it must have. Checks: the topics are those of the
run and no others, each plotted and pose topic has one message per CSV row, the timestamps rise, every plotted
field equals the CSV's column (NaN as null), the poses equal the CSV's x, y and heading, and the path's points
are the reference's. Prints a line per topic; exits 1 with a message on the first mismatch.
"""

import csv
import json
import math
import sys

from mcap.reader import make_reader

POSES = {
    '/pose/true': ('x', 'y', 'theta'),
    '/pose/estimated': ('x_est', 'y_est', 'theta_est'),
    '/pose/reference': ('x_ref', 'y_ref', 'theta_ref'),
}
ALWAYS = ['/tracking_error', '/command', '/wheels', '/drift']
BY_GROUP = {'physics': ['/plant'], 'estimator': ['/estimator'], 'ekf': ['/ekf']}


def fail(message):
    print(message)
    sys.exit(1)


def read_csv(path):
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in row.items()} for row in rows]


def read_mcap(path):
    topics = {}
    with open(path, 'rb') as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            if channel.message_encoding != 'json' or schema.encoding != 'jsonschema':
                fail(f'{channel.topic}: encodings {channel.message_encoding}, {schema.encoding}')
            json.loads(schema.data)
            topics.setdefault(channel.topic, (schema.name, []))[1].append((message.log_time, json.loads(message.data)))
    return topics


def same(a, b):
    return (a is None and math.isnan(b)) or a == b


def check_times(topic, messages, rows):
    times = [t for t, _ in messages]
    if any(b <= a for a, b in zip(times, times[1:])):
        fail(f'{topic}: the timestamps do not rise')
    for (t, m), row in zip(messages, rows):
        if t != round(row['t'] * 1e9):
            fail(f'{topic}: log time {t} ns against t = {row["t"]} s')
        stamp = m['timestamp']
        if stamp['sec'] * 1_000_000_000 + stamp['nsec'] != t:
            fail(f'{topic}: timestamp {stamp} against log time {t}')


def check_pose(topic, messages, rows, columns, key='pose'):
    for (_, m), row in zip(messages, rows):
        pose = m[key] if key == 'pose' else {'position': m['translation'], 'orientation': m['rotation']}
        x, y, theta = (row[c] for c in columns)
        p, q = pose['position'], pose['orientation']
        if (p['x'], p['y']) != (x, y):
            fail(f'{topic} at {row["t"]}: position {p} against {x}, {y}')
        if abs(math.remainder(2 * math.atan2(q['z'], q['w']) - theta, 2 * math.pi)) > 1e-12:
            fail(f'{topic} at {row["t"]}: orientation {q} against heading {theta}')


def main():
    mcap_path, csv_path, groups = sys.argv[1], sys.argv[2], set(sys.argv[3:])
    rows = read_csv(csv_path)
    topics = read_mcap(mcap_path)
    plotted = ALWAYS + [t for g in sorted(groups) for t in BY_GROUP[g]]
    wanted = set(plotted) | set(POSES) | {'/tf', '/path/reference'}
    if set(topics) != wanted:
        fail(f'topics {sorted(topics)}, expected {sorted(wanted)}')
    for topic in sorted(wanted - {'/path/reference'}):
        schema, messages = topics[topic]
        if len(messages) != len(rows):
            fail(f'{topic}: {len(messages)} messages for {len(rows)} rows')
        check_times(topic, messages, rows)
        if topic in POSES:
            check_pose(topic, messages, rows, POSES[topic])
        elif topic == '/tf':
            check_pose(topic, messages, rows, POSES['/pose/true'], key='transform')
        else:
            for (_, m), row in zip(messages, rows):
                for field, value in m.items():
                    if field != 'timestamp' and not same(value, row[field]):
                        fail(f'{topic} at {row["t"]}: {field} = {value} against the CSV\'s {row[field]}')
        print(f'{topic} {len(messages)} messages ({schema})')
    schema, path = topics['/path/reference']
    points = path[0][1]['entities'][0]['lines'][0]['points']
    if len(path) != 1 or [(p['x'], p['y']) for p in points] != [(r['x_ref'], r['y_ref']) for r in rows]:
        fail('/path/reference: its points are not the reference of every sample')
    print(f'/path/reference {len(path)} messages ({schema}), {len(points)} points')


if __name__ == '__main__':
    main()
