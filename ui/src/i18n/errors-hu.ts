// Hungarian wording of every error code (magyar).
import type { ErrorKey } from "./errors-en";

const SAVE_AS_UTF8 =
  "Mentse el újra UTF-8 kódolással: az Excelben azt a fájltípust válassza, amelynek a neve „CSV UTF-8” kezdetű; a LibreOffice-ban jelölje be a „Szűrő beállításainak módosítása” lehetőséget, és válassza a „Unicode (UTF-8)” karakterkészletet";
const NOT_CSV =
  ", nem CSV-fájl. Mentse a pontokat CSV-be (a táblázatkezelőben: Fájl, Mentés másként, „CSV UTF-8”), és azt a fájlt importálja";
const KINDS = "P (pont), V (vektor) vagy C (mintapont) kell";

/** Every error message in Hungarian. */
export const errorsHu: Record<ErrorKey, string> = {
  "error.at.line": "{line}. sor: {message}",
  "error.at.lineColumn": "{line}. sor, {column}. oszlop: {message}",
  "error.in": "{source}: {message}",
  "error.what.point": "a P{index} pont",
  "error.what.vector": "a V{index} vektor végpontja",
  "error.what.sample": "a(z) {index}. mintapont",
  "error.what.r-point": "az R{index} pont",
  "error.what.folder": "egy mappa",
  "error.what.fifo": "egy elnevezett cső (FIFO)",
  "error.what.device": "egy eszköz",
  "error.what.socket": "egy socket",
  "error.what.special": "egy különleges fájl",
  "error.action.open": "megnyitni",
  "error.action.read": "beolvasni",
  "error.action.save": "menteni",
  "error.curve.unknown": "a(z) „{value}” nem görbetípus; a következők egyike kell: {ids}",
  "error.curve.too-few-points":
    "a „{kind}” típushoz legalább {needed} pont kell, de csak {got} van megadva",
  "error.curve.too-many-points":
    "a „{kind}” típus legfeljebb {allowed} pontot fogad el, de {got} van megadva",
  "error.curve.non-finite": "a(z) {index}. pont egyik koordinátája nem véges szám",
  "error.curve.missing-vector":
    "a P{point} pontnak még nincs vektora: Hermite-görbénél minden pontot a vektorának végpontja követ",
  "error.curve.coordinate-too-large":
    "a(z) {index}. pont túl messze van: a koordináták csak ±{limit} között lehetnek",
  "error.curve.bad-t": "a t = {t} paraméternek 0 és 1 közötti számnak kell lennie",
  "error.curve.bad-alpha":
    "az α paraméterezés értéke („{value}”) érvénytelen; 0 és 1 közötti számnak kell lennie (0: egyenletes, 0,5: centripetális, 1: húrhossz szerinti)",
  "error.curve.bad-tension":
    "a τ feszítettség értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: Catmull-Rom, 1: nincs érintő)",
  "error.curve.bad-bias":
    "a B ferdítés értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: a két húr egyforma súllyal)",
  "error.curve.bad-continuity":
    "a C folytonosság értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: sima illesztések)",
  "error.curve.zero-segment":
    "P{first} és P{second} ugyanott van: egy Catmull-Rom-szakaszhoz két különböző pont kell",
  "error.curve.no-such-arc": "nincs {arc}. ív: ennek a görbének {arcs} íve van, 0-tól számozva",
  "error.curve.not-bezier": "csak Bézier-görbe fokszáma növelhető, ez viszont „{kind}” típus",
  "error.curve.no-exact-form":
    "ez a „{kind}” görbe ({points} pont) nem írható fel pontosan „{to}” görbeként",
  "error.curve.not-uniform":
    "a Hermite-alak csak egyenletes Catmull-Rom-görbénél (α = 0) pontos: α = {alpha} esetén a P{point} pontban találkozó két ívnek ott különböző az érintővektora",
  "error.curve.not-cubic":
    "ennek a Bézier-görbének a foka {degree}, tehát nem harmadfokú, ezért nincs egyetlen harmadfokú Bézier-alakja",
  "error.curve.construction-too-large":
    "a de Casteljau-szerkesztés legfeljebb {limit} kontrollpontig jelenik meg, ennek a görbének viszont {points} van",
  "error.sample.bad-step": "a Δt = {dt} lépésköz kívül esik a megengedett 0,0001 … 1 tartományon",
  "error.sample.bad-spacing": "a Δs = {ds} távolság nem pozitív hossz",
  "error.sample.too-many":
    "ez {requested} mintapontot jelentene; egyszerre legfeljebb {limit} engedélyezett",
  "error.file.no-curve-type":
    "a fájl nem adja meg, milyen görbét tartalmaz (nincs benne „# curve:” sor): válasszon görbetípust",
  "error.file.too-large": "a fájl {size} bájtos, de legfeljebb {limit} bájt (32 MiB) importálható",
  "error.image.bad-scale":
    "a kép méretaránya ({scale}) kívül esik a megengedett 0,25 … 8 tartományon",
  "error.image.non-finite": "{what} nem rajzolható ki: egyik koordinátája nem véges szám",
  "error.image.too-far":
    "{what} nem rajzolható ki: több mint 1 000 000 000 egységre van az origótól",
  "error.check.bad-tolerance":
    "a tűrés ({value}) csak vászonegységben megadott, 0 vagy nagyobb szám lehet",
  "error.check.sketch-too-few": "a vázlatos görbéhez legalább 2 pont kell, de csak {got} van",
  "error.exercise.unknown-task":
    "a „{value}” nem feladatszám; 1, 2, 3 vagy 4 várható (vagy custom a görbéből készült feladathoz)",
  "error.exercise.bad": "a feladat hibás: {message}",
  "error.exercise.answer-count": "a válasz {got} pontból áll, de a feladat {expected} pontot kér",
  "error.exercise.file": "a feladatfájl hibás: {message}",
  "error.image.encoding": "a PNG-képet nem sikerült megírni: {reason}",
  "error.encoding.workbook": `ez táblázatkezelő-munkafüzet (.xlsx vagy .ods) vagy más zip-archívum${NOT_CSV}`,
  "error.encoding.old-excel": `ez régi Excel-munkafüzet (.xls)${NOT_CSV}`,
  "error.encoding.png": `ez PNG-kép${NOT_CSV}`,
  "error.encoding.pdf": `ez PDF-dokumentum${NOT_CSV}`,
  "error.encoding.nul-bytes": `a fájl NUL bájtokat tartalmaz, tehát nem egyszerű szöveg (vagy fel nem ismert UTF-16). ${SAVE_AS_UTF8}`,
  "error.encoding.not-utf8": `a fájl nem UTF-8 kódolású szöveg (a {byte} bájt nem olvasható). Valószínűleg regionális kódolással mentették, például Windows-1250 (közép-európai: szlovák, cseh, lengyel, magyar) vagy Windows-1252 (nyugat-európai) kódolással. ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-odd": `a fájl UTF-16 szövegnek látszik, de páratlan számú bájtból áll, tehát csonka vagy sérült. ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-bad": `a fájl UTF-16 szövegnek látszik, de olvashatatlan karaktert tartalmaz. ${SAVE_AS_UTF8}`,
  "error.csv.empty": "a fájl üres; CurveLab-projekt (kind,index,x,y,arc,t) vagy x,y pontlista kell",
  "error.csv.too-many-lines":
    "a fájl több mint {max} sorból áll; a CurveLab legfeljebb {max} sort importál",
  "error.csv.too-many-entries":
    "több mint {max} pont és vektor; a CurveLab legfeljebb {max} pontot és vektort importál",
  "error.csv.unknown-header":
    "kind,index,x,y,arc,t fejléc (egyszerű pontlistánál x,y) vagy egy P,0,120,80 alakú első sor kell; a fájlban ez áll: „{found}”",
  "error.csv.missing-number": "hiányzik az érték ({name}); számot kell megadni",
  "error.csv.not-a-number": "a(z) „{value}” nem szám",
  "error.csv.not-finite": "a(z) „{value}” nem szám: a koordinátáknak véges számoknak kell lenniük",
  "error.csv.number-too-large":
    "a(z) „{value}” túl nagy: a számoknak végesnek kell lenniük (legfeljebb kb. 1,8e308)",
  "error.csv.both-marks":
    "a(z) „{value}” nem szám: tizedespont és tizedesvessző is van benne (ezreselválasztó nem használható)",
  "error.csv.comma-in-comma-file":
    "a(z) „{value}” nem szám: vesszővel tagolt fájlban a tizedesjel a pont (írja így: {fixed})",
  "error.csv.many-marks":
    "a(z) „{value}” nem szám: egynél több tizedesjel van benne (ezreselválasztó nem használható)",
  "error.csv.spaces-in-number":
    "a(z) „{value}” nem szám: számon belül nem lehet szóköz vagy ezreselválasztó",
  "error.csv.comma-after-point":
    "ebben a számban tizedesvessző van, a(z) {first}. sorban viszont tizedespont; az egész fájlban egyféle tizedesjelet használjon",
  "error.csv.point-after-comma":
    "ebben a számban tizedespont van, a(z) {first}. sorban viszont tizedesvessző; az egész fájlban egyféle tizedesjelet használjon",
  "error.csv.bad-index":
    "a(z) „{value}” nem index; 0, 1, 2, … egész szám kell (legfeljebb 9 számjegy)",
  "error.csv.unclosed-quote":
    'a mezőt nyitó idézőjel ebben a sorban nincs lezárva; hiányzik a záró "',
  "error.csv.text-after-quote":
    "váratlan szöveg a záró idézőjel után: „{text}”; a(z) „{delimiter}” elválasztó vagy a sor vége kell",
  "error.csv.text-after-quote-tab":
    "váratlan szöveg a záró idézőjel után: „{text}”; tabulátor elválasztó vagy a sor vége kell",
  "error.csv.arc-or-t-in-point-row":
    "a(z) „{value}” nem való ide: egy {row} sorban az arc és a t üresen marad",
  "error.csv.length-in-point-row":
    "a(z) „{value}” nem való ide: egy {row} sorban az s üresen marad (az s a görbe hossza egy C sor mintapontjáig)",
  "error.csv.missing-arc": "hiányzik az arc; a C sorba be kell írni az ív számát (0, 1, 2, …)",
  "error.csv.missing-kind": `hiányzik a sor fajtája (kind); ${KINDS}`,
  "error.csv.unknown-kind": `a(z) „{value}” nem sorfajta; ${KINDS}`,
  "error.csv.extra-field":
    "váratlan érték: „{value}”; egy sorban legfeljebb 6 mező lehet (kind,index,x,y,arc,t)",
  "error.csv.extra-field-with-length":
    "váratlan érték: „{value}”; egy sorban legfeljebb 7 mező lehet (kind,index,x,y,arc,t,s)",
  "error.csv.extra-column":
    "váratlan érték: „{value}”; az egyszerű pontlistának két oszlopa van, x és y",
  "error.csv.newer-version":
    "ez a fájl a CurveLab {version}. fájlformátumában van, amelyet egy újabb CurveLab készített; ez a verzió az 1. formátumot olvassa",
  "error.csv.missing-version": "hiányzik a fájlformátum verziója; „# curvelab 1” kell",
  "error.csv.bad-version": "a(z) „{value}” nem fájlformátum-verzió; „# curvelab 1” kell",
  "error.csv.second-curve-line":
    "második „# curve:” sor; a görbetípus már meg van adva a(z) {first}. sorban",
  "error.csv.missing-curve-type":
    "a „# curve:” után hiányzik a görbetípus; a következők egyike kell: {ids}",
  "error.csv.unknown-curve-type": "a(z) „{value}” nem görbetípus; a következők egyike kell: {ids}",
  "error.csv.vector-before-point":
    "a V {index} a saját P {index} pontja előtt áll; minden V sort az azonos indexű P sor után írjon",
  "error.csv.repeated-point":
    "a P {index} már szerepel a(z) {first}. sorban; itt P {expected} következik (a P sorok számozása 0, 1, 2, … sorrendben)",
  "error.csv.repeated-vector":
    "a V {index} kétszer szerepel; itt V {expected} következik (a V sorok számozása 0, 1, 2, … sorrendben)",
  "error.csv.index-gap":
    "itt {row} {expected} következne, de {row} {index} áll itt: a {row} sorok számozása 0, 1, 2, … sorrendben, kihagyás nélkül",
  "error.csv.t-out-of-range": "a t = {t} kívül esik a 0 … 1 intervallumon",
  "error.csv.first-arc-not-zero":
    "itt a 0. ív következne, de a(z) {arc}. ív áll itt: a C sorok ívenként követik egymást, a 0. ívtől kezdve",
  "error.csv.arc-gap":
    "itt a(z) {current}. vagy a(z) {next}. ív következne, de a(z) {arc}. ív áll itt: a C sorok ívenként követik egymást, a 0. ívtől kezdve",
  "error.csv.arc-start":
    "a(z) {arc}. ív t = {t} értéknél kezdődik; minden ív mintapontjai t = 0-nál kezdődnek",
  "error.csv.arc-end":
    "a(z) {arc}. ív t = {t} értéknél ér véget; minden ív mintapontjai t = 1-nél érnek véget",
  "error.csv.t-not-increasing":
    "a t = {t} nem nagyobb az előző t = {previous} értéknél; egy ív mintapontjainak t értéke növekvő",
  "error.csv.missing-vector-row":
    "a P {index} pontnak nincs V sora: a fájlban {points} P sor van, de csak {vectors} V sor; Hermite-fájlban minden pontnak megvan a vektorát megadó V sora (csak az utolsó pontnál maradhat el)",
  "error.csv.bad-alpha":
    "az α paraméterezés értéke („{value}”) érvénytelen; 0 és 1 közötti számnak kell lennie (0: egyenletes, 0,5: centripetális, 1: húrhossz szerinti)",
  "error.csv.bad-tension":
    "a τ feszítettség értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: Catmull-Rom, 1: nincs érintő)",
  "error.csv.bad-bias":
    "a B ferdítés értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: a két húr egyforma súllyal)",
  "error.csv.bad-continuity":
    "a C folytonosság értéke („{value}”) érvénytelen; −1 és 1 közötti számnak kell lennie (0: sima illesztések)",
  "error.csv.second-setting-line":
    "második „# {name}:” sor; ez az érték egy korábbi sorban már meg van adva ({first}. sor)",
  "error.io.not-found": "Nem sikerült {action} ezt a fájlt: {file}. Nincs ilyen fájl vagy mappa.",
  "error.io.permission-denied":
    "Nem sikerült {action} ezt a fájlt: {file}. Nincs hozzá jogosultság; válasszon másik mappát.",
  "error.io.disk-full":
    "Nem sikerült {action} ezt a fájlt: {file}. Megtelt a lemez; szabadítson fel helyet, és próbálja újra.",
  "error.io.locked":
    "Nem sikerült {action} ezt a fájlt: {file}. Egy másik program használja; zárja be abban a programban, és próbálja újra.",
  "error.io.other": "Nem sikerült {action} ezt a fájlt: {file}. Ok: {reason}.",
  "error.io.read-only":
    "Nem sikerült {action} ezt a fájlt: {file}. A fájl írásvédett; mentse más néven, vagy előbb kapcsolja ki az írásvédettségét.",
  "error.io.folder": "Nem sikerült {action} ezt az elemet: {file}. Ez mappa, nem fájl.",
  "error.io.not-chosen":
    "A CurveLab csak azokat a fájlokat és mappákat olvassa és írja, amelyeket a párbeszédablakaiban kiválaszt, vagy az ablakára húz.",
  "error.io.not-a-file":
    "Nem sikerült {action} ezt az elemet: {file}. Ez {what}, nem fájl; a CurveLab csak lemezen lévő fájlokat olvas és ír.",
  "error.review.batch": "Egyszerre legfeljebb {limit} fájl olvasható be.",
  "error.review.no-csv-in":
    "Ebben a mappában nincs CSV-fájl: {folder}. Válassza a beadott munkákat tartalmazó mappát.",
  "error.review.no-csv": "Nincs ellenőrizhető CSV-fájl.",
  "error.review.too-many":
    "{count} fájlt választott, de egy ellenőrzés legfeljebb {limit} fájlt fogad: ellenőrizze őket mappánként.",
  "error.internal.stopped": "A feldolgozás leállt: {reason}.",
  "error.internal.bad-request": "A kérést nem sikerült beolvasni: {reason}.",
  "error.import.too-large": "A(z) {file} fájl túl nagy az importáláshoz.",
};
