// Slovak wording of every error code (slovenčina).
import type { ErrorKey } from "./errors-en";

const SAVE_AS_UTF8 =
  "Uložte ho znova v kódovaní UTF-8: v Exceli zvoľte typ súboru, ktorého názov sa začína „CSV UTF-8“; v LibreOffice zaškrtnite „Upraviť nastavenie filtra“ a zvoľte znakovú sadu „Unicode (UTF-8)“";
const NOT_CSV =
  ", nie súbor CSV. Uložte body ako CSV (v tabuľkovom programe: Súbor, Uložiť ako, „CSV UTF-8“) a importujte ten súbor";
const KINDS = "očakáva sa P (bod), V (vektor) alebo C (vzorka krivky)";

/** Every error message in Slovak. */
export const errorsSk: Record<ErrorKey, string> = {
  "error.at.line": "riadok {line}: {message}",
  "error.at.lineColumn": "riadok {line}, stĺpec {column}: {message}",
  "error.in": "{source}: {message}",
  "error.what.point": "bod P{index}",
  "error.what.vector": "koncový bod vektora V{index}",
  "error.what.sample": "vzorka krivky č. {index}",
  "error.what.r-point": "bod R{index}",
  "error.what.folder": "priečinok",
  "error.what.fifo": "pomenovaná rúra (FIFO)",
  "error.what.device": "zariadenie",
  "error.what.socket": "soket",
  "error.what.special": "špeciálny súbor",
  "error.action.open": "otvoriť",
  "error.action.read": "prečítať",
  "error.action.save": "uložiť",
  "error.curve.unknown": "„{value}“ nie je typ krivky; očakáva sa jeden z typov {ids}",
  "error.curve.too-few-points":
    "pre typ „{kind}“ musí byť počet bodov aspoň {needed}, ale je {got}",
  "error.curve.too-many-points":
    "pre typ „{kind}“ môže byť počet bodov najviac {allowed}, ale je {got}",
  "error.curve.non-finite": "bod {index} má súradnicu, ktorá nie je konečné číslo",
  "error.curve.missing-vector":
    "P{point} ešte nemá vektor: pri Hermitovej krivke musí za každým bodom nasledovať koncový bod jeho vektora",
  "error.curve.coordinate-too-large":
    "bod {index} leží príliš ďaleko: súradnice musia byť v rozsahu ±{limit}",
  "error.curve.bad-t": "parameter t = {t} musí byť číslo od 0 do 1",
  "error.curve.bad-alpha":
    "„{value}“ nie je parametrizácia α; očakáva sa číslo od 0 do 1 (0 rovnomerná, 0,5 centripetálna, 1 tetivová)",
  "error.curve.bad-tension":
    "„{value}“ nie je napätie τ; očakáva sa číslo od −1 do 1 (0 Catmull-Rom, 1 bez dotyčníc)",
  "error.curve.bad-bias":
    "„{value}“ nie je sklon B; očakáva sa číslo od −1 do 1 (0 obe tetivy rovnako)",
  "error.curve.bad-continuity":
    "„{value}“ nie je spojitosť C; očakáva sa číslo od −1 do 1 (0 hladké spoje)",
  "error.curve.zero-segment":
    "P{first} a P{second} sú na tom istom mieste: úsek krivky Catmull-Rom potrebuje dva rôzne body",
  "error.curve.no-such-arc":
    "oblúk {arc} neexistuje: počet oblúkov tejto krivky je {arcs}, číslujú sa od 0",
  "error.curve.not-bezier": "zvýšiť stupeň možno len Bézierovej krivke, toto je však typ „{kind}“",
  "error.curve.no-exact-form":
    "krivka typu „{kind}“ s {points} bodmi nemá presný tvar krivky typu „{to}“",
  "error.curve.not-uniform":
    "Hermitov tvar je presný len pre rovnomernú krivku Catmull-Rom (α = 0): pri α = {alpha} majú dva oblúky, ktoré sa stretávajú v bode P{point}, v ňom rôzne dotyčnicové vektory",
  "error.curve.not-cubic":
    "Bézierova krivka stupňa {degree} nie je kubika, a preto nemá jediný kubický Bézierov tvar",
  "error.curve.construction-too-large":
    "konštrukcia de Casteljau sa zobrazuje najviac pre {limit} riadiacich bodov, táto krivka ich má {points}",
  "error.sample.bad-step": "krok Δt = {dt} je mimo povoleného rozsahu 0,0001 … 1",
  "error.sample.bad-spacing": "rozostup Δs = {ds} nie je kladná dĺžka",
  "error.sample.too-many":
    "počet vzoriek krivky by bol {requested}; naraz ich môže byť najviac {limit}",
  "error.file.no-curve-type":
    "súbor neuvádza, aký typ krivky obsahuje (chýba v ňom riadok „# curve:“): vyberte typ krivky",
  "error.file.too-large":
    "súbor má {size} bajtov, importovať sa dá najviac {limit} bajtov (32 MiB)",
  "error.image.bad-scale": "mierka obrázka {scale} je mimo povoleného rozsahu 0,25 … 8",
  "error.image.non-finite": "{what} sa nedá nakresliť: niektorá súradnica nie je konečné číslo",
  "error.image.too-far":
    "{what} sa nedá nakresliť: leží ďalej ako 1 000 000 000 jednotiek od začiatku súradnicovej sústavy",
  "error.check.bad-tolerance": "tolerancia {value} musí byť počet jednotiek plátna, 0 alebo viac",
  "error.check.sketch-too-few":
    "načrtnutá krivka potrebuje aspoň 2 body, ale {got, plural, one {má len # bod} few {má len # body} other {má # bodov}}",
  "error.exercise.unknown-task":
    "„{value}“ nie je úloha cvičenia; očakáva sa 1, 2, 3 alebo 4 (alebo custom pre cvičenie vytvorené z krivky)",
  "error.exercise.bad": "cvičenie nie je v poriadku: {message}",
  "error.exercise.answer-count":
    "odpoveď má {got, plural, one {# bod} few {# body} other {# bodov}}, ale cvičenie žiada {expected, plural, one {# bod} few {# body} other {# bodov}}",
  "error.exercise.file": "súbor cvičenia nie je v poriadku: {message}",
  "error.image.encoding": "obrázok PNG sa nepodarilo zapísať: {reason}",
  "error.encoding.workbook": `toto je zošit tabuľkového programu (.xlsx alebo .ods) alebo iný archív zip${NOT_CSV}`,
  "error.encoding.old-excel": `toto je starý zošit Excelu (.xls)${NOT_CSV}`,
  "error.encoding.png": `toto je obrázok PNG${NOT_CSV}`,
  "error.encoding.pdf": `toto je dokument PDF${NOT_CSV}`,
  "error.encoding.nul-bytes": `súbor obsahuje bajty NUL, takže to nie je obyčajný text (alebo je to UTF-16, ktoré sa nepodarilo rozpoznať). ${SAVE_AS_UTF8}`,
  "error.encoding.not-utf8": `súbor nie je text v kódovaní UTF-8 (bajt {byte} sa nedá prečítať). Pravdepodobne bol uložený v regionálnom kódovaní, napríklad Windows-1250 (stredoeurópske: slovenčina, čeština, poľština, maďarčina) alebo Windows-1252 (západoeurópske). ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-odd": `súbor vyzerá ako text v UTF-16, ale má nepárny počet bajtov, takže je skrátený alebo poškodený. ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-bad": `súbor vyzerá ako text v UTF-16, ale obsahuje znak, ktorý sa nedá prečítať. ${SAVE_AS_UTF8}`,
  "error.csv.empty":
    "súbor je prázdny; očakáva sa projekt CurveLabu (kind,index,x,y,arc,t) alebo zoznam bodov x,y",
  "error.csv.too-many-lines":
    "súbor má viac ako {max} riadkov; CurveLab importuje najviac {max} riadkov",
  "error.csv.too-many-entries":
    "viac ako {max} bodov a vektorov; CurveLab importuje najviac {max} bodov a vektorov",
  "error.csv.unknown-header":
    "očakáva sa hlavička kind,index,x,y,arc,t (alebo x,y pre obyčajný zoznam bodov) alebo prvý riadok ako P,0,120,80; nájdené: „{found}“",
  "error.csv.missing-number": "chýba {name}; očakáva sa číslo",
  "error.csv.not-a-number": "„{value}“ nie je číslo",
  "error.csv.not-finite": "„{value}“ nie je číslo: súradnice musia byť konečné čísla",
  "error.csv.number-too-large":
    "„{value}“ je príliš veľké číslo: čísla musia byť konečné (najviac približne 1,8e308)",
  "error.csv.both-marks":
    "„{value}“ nie je číslo: má desatinnú bodku aj desatinnú čiarku (oddeľovače tisícov nie sú povolené)",
  "error.csv.comma-in-comma-file":
    "„{value}“ nie je číslo: v súbore oddeľovanom čiarkami je desatinným znakom bodka (napíšte {fixed})",
  "error.csv.many-marks":
    "„{value}“ nie je číslo: má viac ako jeden desatinný znak (oddeľovače tisícov nie sú povolené)",
  "error.csv.spaces-in-number":
    "„{value}“ nie je číslo: medzery a oddeľovače tisícov nie sú v čísle povolené",
  "error.csv.comma-after-point":
    "toto číslo má desatinnú čiarku, ale na riadku {first} je desatinná bodka; v celom súbore používajte jeden desatinný znak",
  "error.csv.point-after-comma":
    "toto číslo má desatinnú bodku, ale na riadku {first} je desatinná čiarka; v celom súbore používajte jeden desatinný znak",
  "error.csv.bad-index":
    "„{value}“ nie je index; očakáva sa celé číslo 0, 1, 2, … (najviac 9 číslic)",
  "error.csv.unclosed-quote":
    'úvodzovky, ktoré otvárajú toto pole, sa na tomto riadku neuzatvárajú; chýbajú koncové úvodzovky "',
  "error.csv.text-after-quote":
    "neočakávaný text „{text}“ za koncovými úvodzovkami; očakáva sa oddeľovač „{delimiter}“ alebo koniec riadka",
  "error.csv.text-after-quote-tab":
    "neočakávaný text „{text}“ za koncovými úvodzovkami; očakáva sa oddeľovač tabulátor alebo koniec riadka",
  "error.csv.arc-or-t-in-point-row":
    "„{value}“ sem nepatrí: v riadku {row} zostávajú arc a t prázdne",
  "error.csv.length-in-point-row":
    "„{value}“ sem nepatrí: v riadku {row} zostáva s prázdne (s je dĺžka krivky po vzorku riadka C)",
  "error.csv.missing-arc": "chýba arc; riadok C potrebuje číslo svojho oblúka (0, 1, 2, …)",
  "error.csv.missing-kind": `chýba druh riadka (kind); ${KINDS}`,
  "error.csv.unknown-kind": `„{value}“ nie je druh riadka; ${KINDS}`,
  "error.csv.extra-field":
    "neočakávaná hodnota „{value}“: riadok má najviac 6 polí (kind,index,x,y,arc,t)",
  "error.csv.extra-field-with-length":
    "neočakávaná hodnota „{value}“: riadok má najviac 7 polí (kind,index,x,y,arc,t,s)",
  "error.csv.extra-column":
    "neočakávaná hodnota „{value}“: obyčajný zoznam bodov má dva stĺpce, x a y",
  "error.csv.newer-version":
    "tento súbor je vo formáte CurveLabu {version}, ktorý vytvorila novšia verzia CurveLabu; táto verzia číta formát 1",
  "error.csv.missing-version": "chýba verzia formátu súboru; očakáva sa „# curvelab 1“",
  "error.csv.bad-version": "„{value}“ nie je verzia formátu súboru; očakáva sa „# curvelab 1“",
  "error.csv.second-curve-line":
    "druhý riadok „# curve:“; typ krivky je už určený na riadku {first}",
  "error.csv.missing-curve-type": "za „# curve:“ chýba typ krivky; očakáva sa jeden z typov {ids}",
  "error.csv.unknown-curve-type": "„{value}“ nie je typ krivky; očakáva sa jeden z typov {ids}",
  "error.csv.vector-before-point":
    "V {index} je pred svojím bodom P {index}; každý riadok V dajte za riadok P s tým istým indexom",
  "error.csv.repeated-point":
    "P {index} už je na riadku {first}; tu sa očakáva P {expected} (riadky P sa číslujú 0, 1, 2, … po poradí)",
  "error.csv.repeated-vector":
    "V {index} je v súbore dvakrát; tu sa očakáva V {expected} (riadky V sa číslujú 0, 1, 2, … po poradí)",
  "error.csv.index-gap":
    "tu sa očakáva {row} {expected}, ale je tu {row} {index}: riadky {row} sa číslujú 0, 1, 2, … po poradí, bez medzier",
  "error.csv.t-out-of-range": "t = {t} je mimo intervalu 0 … 1",
  "error.csv.first-arc-not-zero":
    "tu sa očakáva oblúk 0, ale je tu oblúk {arc}: riadky C idú oblúk po oblúku, od oblúka 0",
  "error.csv.arc-gap":
    "tu sa očakáva oblúk {current} alebo {next}, ale je tu oblúk {arc}: riadky C idú oblúk po oblúku, od oblúka 0",
  "error.csv.arc-start":
    "oblúk {arc} začína pri t = {t}; vzorky každého oblúka sa začínajú pri t = 0",
  "error.csv.arc-end": "oblúk {arc} končí pri t = {t}; vzorky každého oblúka končia pri t = 1",
  "error.csv.t-not-increasing":
    "t = {t} nie je väčšie ako predchádzajúce t = {previous}; vzorky oblúka idú podľa t vzostupne",
  "error.csv.missing-vector-row":
    "P {index} nemá riadok V: počet riadkov P v súbore je {points}, ale riadkov V len {vectors}; v súbore Hermitovej krivky má každý bod riadok V so svojím vektorom (bez neho môže byť iba posledný bod)",
  "error.csv.bad-alpha":
    "„{value}“ nie je parametrizácia α; očakáva sa číslo od 0 do 1 (0 rovnomerná, 0,5 centripetálna, 1 tetivová)",
  "error.csv.bad-tension":
    "„{value}“ nie je napätie τ; očakáva sa číslo od −1 do 1 (0 Catmull-Rom, 1 bez dotyčníc)",
  "error.csv.bad-bias":
    "„{value}“ nie je sklon B; očakáva sa číslo od −1 do 1 (0 obe tetivy rovnako)",
  "error.csv.bad-continuity":
    "„{value}“ nie je spojitosť C; očakáva sa číslo od −1 do 1 (0 hladké spoje)",
  "error.csv.second-setting-line":
    "druhý riadok „# {name}:“; táto hodnota je už určená na riadku {first}",
  "error.io.not-found":
    "Súbor {file} sa nepodarilo {action}: taký súbor alebo priečinok neexistuje.",
  "error.io.permission-denied":
    "Súbor {file} sa nepodarilo {action}: prístup bol zamietnutý. Vyberte iný priečinok.",
  "error.io.disk-full":
    "Súbor {file} sa nepodarilo {action}: disk je plný. Uvoľnite miesto a skúste to znova.",
  "error.io.locked":
    "Súbor {file} sa nepodarilo {action}: je otvorený v inom programe. Zatvorte ho v tom programe a skúste to znova.",
  "error.io.other": "Súbor {file} sa nepodarilo {action}: {reason}.",
  "error.io.read-only":
    "Súbor {file} sa nepodarilo {action}: súbor je iba na čítanie. Uložte ho pod iným názvom alebo mu najprv vypnite atribút „Iba na čítanie“.",
  "error.io.folder": "Súbor {file} sa nepodarilo {action}: je to priečinok, nie súbor.",
  "error.io.not-chosen":
    "CurveLab číta a zapisuje iba súbory a priečinky, ktoré vyberiete v jeho dialógoch alebo pretiahnete do jeho okna.",
  "error.io.not-a-file":
    "{file} sa nepodarilo {action}: je to {what}, nie súbor. CurveLab číta a zapisuje iba súbory na disku.",
  "error.review.batch": "Naraz sa načíta najviac {limit} súborov.",
  "error.review.no-csv-in":
    "V priečinku {folder} nie sú žiadne súbory CSV: vyberte priečinok s odovzdanými prácami.",
  "error.review.no-csv": "Nie sú tu žiadne súbory CSV na kontrolu.",
  "error.review.too-many":
    "Vybraných súborov je {count}, ale kontrola pojme najviac {limit}: kontrolujte ich po priečinkoch.",
  "error.internal.stopped": "Spracovanie sa zastavilo: {reason}.",
  "error.internal.bad-request": "Požiadavku sa nepodarilo prečítať: {reason}.",
  "error.import.too-large": "Súbor {file} je na import príliš veľký.",
};
