"""Reads a workbook with openpyxl (Debian's /usr/bin/python3) and prints one JSON object:
  sheets: [{name, max_row, max_column, freeze_panes, auto_filter, tables, orientation, paper_size,
            fit_to_page, fit_to_width, fit_to_height, print_title_rows, print_title_cols, state, scale,
            margins [left, right, top, bottom] (inches), column_breaks (openpyxl's break ids: the
            page's last column, 1-based), columns [{width, hidden}], header_left, headers, rows}]
    rows: the data rows below the header as cached values (data_only=True)
  formulas: [{sheet, cell, formula, cached, evaluated}] for every formula cell; `evaluated` is
    this script's own evaluation of the formula over the cached cell values (SUM, SUMIF, COUNTA, COUNTIF,
    MAX, MIN over one or more ranges, also on quoted sheet names such as 'Joints (2)'; COUNTIF's
    criterion a number or text, optionally after = <> < <= > >=; + - * / of cell references), null
    when it cannot evaluate it.
Usage: /usr/bin/python3 tests/support/xlsx_check.py FILE.xlsx
"""
import json
import re
import sys

import openpyxl
from openpyxl.utils import get_column_letter, range_boundaries

path = sys.argv[1]
formulas_book = openpyxl.load_workbook(path, data_only=False)
values_book = openpyxl.load_workbook(path, data_only=True)


def cell_value(sheet_name, ref):
    return values_book[sheet_name][ref].value


def range_values(sheet_name, ref):
    min_col, min_row, max_col, max_row = range_boundaries(ref)
    sheet = values_book[sheet_name]
    return [sheet.cell(row=r, column=c).value
            for r in range(min_row, max_row + 1) for c in range(min_col, max_col + 1)]


def criterion_matches(value, criterion):
    """COUNTIF's criterion as Excel reads it: an optional comparison, then a number or text."""
    op, operand = re.fullmatch(r"(<=|>=|<>|<|>|=)?(.*)", criterion).groups()
    try:
        number = float(operand)
    except ValueError:
        number = None
    if number is None or not isinstance(value, (int, float)) or isinstance(value, bool):
        equal = str(value) == operand
        return {None: equal, "=": equal, "<>": not equal}.get(op, False)
    return {None: value == number, "=": value == number, "<>": value != number, "<": value < number,
            "<=": value <= number, ">": value > number, ">=": value >= number}[op]


FUNCTION = re.compile(r"(SUMIF|SUM|COUNTA|COUNTIF|MAX|MIN)\(((?:'[^']*'|[^()'])*)\)")
REFERENCE = re.compile(r"(?:(\w+)!)?\$?([A-Z]{1,3})\$?([0-9]+)")


def evaluate(formula, home_sheet):
    expression = formula.lstrip("=")

    def reference_range(text):
        sheet, _, ref = text.rpartition("!")
        if sheet.startswith("'") and sheet.endswith("'"):
            sheet = sheet[1:-1].replace("''", "'")
        return range_values(sheet or home_sheet, ref.replace("$", ""))

    def arguments(text):  # split at commas outside quoted sheet names and strings
        parts, current, quote = [], "", None
        for ch in text:
            if quote:
                quote = None if ch == quote else quote
            elif ch in "'\"":
                quote = ch
            elif ch == ",":
                parts.append(current.strip())
                current = ""
                continue
            current += ch
        parts.append(current.strip())
        return parts

    def call(match):
        name, args = match.group(1), match.group(2)
        if name == "COUNTIF":
            ref, criterion = arguments(args)
            criterion = criterion.strip('"')
            return repr(sum(1 for v in reference_range(ref) if criterion_matches(v, criterion)))
        if name == "SUMIF":
            ref, criterion, sum_ref = arguments(args)
            criterion = criterion.strip('"')
            total = 0.0
            for v, w in zip(reference_range(ref), reference_range(sum_ref)):
                if criterion_matches(v, criterion) and isinstance(w, (int, float)) and not isinstance(w, bool):
                    total += w
            return repr(total)
        values = [v for ref in arguments(args) for v in reference_range(ref)]
        if name == "COUNTA":
            return repr(sum(1 for v in values if v is not None and v != ""))
        numbers = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
        if name == "SUM":
            total = 0.0
            for v in numbers:
                total += v
            return repr(total)
        if name == "MAX":
            return repr(max(numbers) if numbers else 0)
        return repr(min(numbers) if numbers else 0)

    expression = FUNCTION.sub(call, expression)

    def single(match):
        value = cell_value(match.group(1) or home_sheet, match.group(2) + match.group(3))
        return repr(float(value))

    expression = REFERENCE.sub(single, expression)
    if not re.fullmatch(r"[0-9eE+\-*/(). ]+", expression):
        return None
    return eval(expression, {"__builtins__": {}})  # only numbers and operators remain


def plain(value):
    if isinstance(value, (int, float, str, bool)) or value is None:
        return value
    return str(value)


created = formulas_book.properties.created
report = {"sheets": [], "formulas": [], "created": created.strftime("%Y-%m-%d") if created else None}
for sheet in formulas_book.worksheets:
    values = values_book[sheet.title]
    headers = [c.value for c in sheet[1]] if sheet.max_row >= 1 else []
    rows = [[plain(c.value) for c in row] for row in values.iter_rows(min_row=2)]
    report["sheets"].append({
        "name": sheet.title,
        "max_row": sheet.max_row,
        "max_column": sheet.max_column,
        "freeze_panes": sheet.freeze_panes,
        "auto_filter": sheet.auto_filter.ref,
        "tables": len(sheet.tables),
        "orientation": sheet.page_setup.orientation,
        "paper_size": sheet.page_setup.paperSize,
        "fit_to_page": bool(sheet.sheet_properties.pageSetUpPr and sheet.sheet_properties.pageSetUpPr.fitToPage),
        "fit_to_width": sheet.page_setup.fitToWidth,
        "fit_to_height": sheet.page_setup.fitToHeight,
        "print_title_rows": sheet.print_title_rows,
        "print_title_cols": sheet.print_title_cols,
        "state": sheet.sheet_state,
        "scale": sheet.page_setup.scale,
        "margins": [sheet.page_margins.left, sheet.page_margins.right, sheet.page_margins.top,
                    sheet.page_margins.bottom],
        "column_breaks": [b.id for b in sheet.col_breaks.brk],
        # Per column A, B, …: the stored width (None: Excel's default) and whether it is hidden.
        "columns": [{"width": sheet.column_dimensions[get_column_letter(c)].width
                     if get_column_letter(c) in sheet.column_dimensions else None,
                     "hidden": bool(sheet.column_dimensions[get_column_letter(c)].hidden)
                     if get_column_letter(c) in sheet.column_dimensions else False}
                    for c in range(1, sheet.max_column + 1)],
        "header_left": sheet.oddHeader.left.text,
        "headers": headers,
        "rows": rows,
    })
    for row in sheet.iter_rows():
        for c in row:
            if isinstance(c.value, str) and c.value.startswith("="):
                report["formulas"].append({
                    "sheet": sheet.title,
                    "cell": c.coordinate,
                    "formula": c.value,
                    "cached": plain(values[c.coordinate].value),
                    "evaluated": evaluate(c.value, sheet.title),
                })
print(json.dumps(report))
